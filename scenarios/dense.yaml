# Avoidance under stress: 100 robots fill half of a 20 x 10 map from its centre, with rubble in half the
# cells and short explore times, so robots cross each other's paths all the time.
#   hexswarm validate scenarios/dense.yaml
name: dense
seed: 1
map:
  width: 20
  height: 10
  explore_time: [1, 10]
robots:
  count: 100
  start: center
strategy: gebea
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
gebea: {consult: off}
motion:
  rubble_density: 0.5
