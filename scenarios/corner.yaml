# The paper's team and map, deployed in a cluster at the north-west corner instead of a line: most
# robots start inside the cluster with no expansion next to them.
name: corner
seed: 1
map:
  width: 20
  height: 20
  explore_time: [1, 30]
robots:
  count: 10
  start: corner
strategy: gebea
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
gebea: {consult: alarm}
