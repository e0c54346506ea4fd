# The paper scenario with a realistic radio: 1 tick per hop and 10% of hops lost. Beliefs diverge, so
# robots explore some cells twice; each robot keeps its own belief here (small teams only).
name: lossy-radio
seed: 1
map:
  width: 20
  height: 20
  explore_time: [1, 30]
robots:
  count: 10
  start: line
strategy: gebea
comm: {range: 1, hop_latency: 1, loss: 0.1, hello_timeout: 5, share: network}
gebea: {consult: alarm}
