# Nine robots in a line at the west edge and one deployed far to the east, out of radio range of the
# group (paper section 4.2). The stray runs the asterisk search from its start cell (rays of 6 cells
# along the six directions, doubling each round) until it hears the network, then joins it.
name: strays
seed: 1
map:
  width: 20
  height: 20
  explore_time: [1, 30]
robots:
  count: 10
  start: [[0, 0], [0, 1], [0, 2], [0, 3], [0, 4], [0, 5], [0, 6], [0, 7], [0, 8], [15, 12]]
strategy: gebea
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
gebea: {consult: alarm, stall: regroup, asterisk_radius: 6}
