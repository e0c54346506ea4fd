# A larger area: 100 robots on a 100 x 100 map (10,000 cells), starting in a line down the west edge.
name: large
seed: 1
map:
  width: 100
  height: 100
  explore_time: [1, 30]
robots:
  count: 100
  start: line
strategy: gebea
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
gebea: {consult: alarm}
