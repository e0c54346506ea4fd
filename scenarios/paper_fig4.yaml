# The paper's Figure 4 setting (Cui, Ragade, Elmaghraby 2004, section 5): n = 10 robots, explore times
# 1..T with T = 30, radio reaching the six neighbouring cells, robots in a line at the west edge (the
# formation parallel alignment needs, so both strategies start alike). The paper does not give the map
# size; 20 x 20 is ours.
#
# gebea.consult: alarm is the paper's router consult (section 4.3). comm.share: network is the honest
# model (knowledge moves only over the ad hoc network); --set comm.share=global gives the paper's
# assumption of a complete global table. See the README for both, with and without the consult.
name: paper-fig4
seed: 1
map:
  width: 20
  height: 20
  explore_time: [1, 30]
robots:
  count: 10
  start: line
strategy: gebea
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
gebea: {consult: alarm}
