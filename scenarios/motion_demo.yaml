# The motion level's showcase: 40 robots among rubble on a 24 x 16 map, GEBEA issuing the waypoints.
#   hexswarm validate scenarios/motion_demo.yaml
#   hexswarm run scenarios/motion_demo.yaml --level motion --frames
# Rubble: a piece in about a third of the cells, from the seed, always clear of the lanes between cell
# centres; a collapsed block of cells in the middle.
name: motion-demo
seed: 1
map:
  width: 24
  height: 16
  explore_time: [1, 30]
  blocked: [[11, 6], [12, 6], [11, 7], [12, 7], [13, 7], [11, 8], [12, 8]]
robots:
  count: 40
  start: corner
strategy: gebea
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
gebea: {consult: alarm}
motion:
  cell_radius: 1.0
  robot_radius: 0.15
  max_speed: 0.5
  max_accel: 1.0
  time_step: 0.05
  rubble_density: 0.3
render: {every: 20}
