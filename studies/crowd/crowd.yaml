# The crowd: 70 robots from a corner on 14 x 12 cells (0.42 a cell), bodies of 0.25 cell radii
# (the largest the reader accepts), no rubble. Until the crowd protocol (docs/model.md, "Crowds") it was
# INVALID at the motion level for every strategy: robots circling short of a waypoint on which another
# robot stood ("robot 4 never reached its waypoint ..."). The base of studies/crowd/validation.yaml.
name: crowd
seed: 1
map: {width: 14, height: 12, explore_time: [1, 6]}
robots: {count: 70, start: corner}
strategy: gebea
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
motion: {robot_radius: 0.25, rubble_density: 0.0}
