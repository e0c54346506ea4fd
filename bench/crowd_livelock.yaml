# Issue 22's crowd, reproduced (not a shipped scenario: it is INVALID at the motion level today, which
# the shipped-scenario tests would refuse): 70 robots from a corner on 14 x 12 cells (0.42 a cell),
# bodies of 0.25 cell radii (the largest the reader accepts), no rubble. On main at a4063ba,
# `hexswarm validate bench/crowd_livelock.yaml --strategy S` (about 11 s each): cohesive and gebea both
# INVALID at the tick limit (6,376 steps, 160/168 cells for cohesive): robots circling short of their
# waypoints ("robot 4 never reached its waypoint ...") and one robot-robot contact. The crowd protocol
# of issue 22 should make this valid for every strategy.
name: crowd
seed: 1
map: {width: 14, height: 12, explore_time: [1, 6]}
robots: {count: 70, start: corner}
strategy: gebea
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
motion: {robot_radius: 0.25, rubble_density: 0.0}
