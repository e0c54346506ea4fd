# A map laid out as hex cells, made by:
#   hexswarm import map turtlebot3_world/map.yaml --cell 0.4 --clip -3,-2.7,2.75,2.65 --start origin --robots 10 --name turtlebot3_world --out turtlebot3_world.yaml
# from the ROS occupancy grid:
#   map.yaml: 131 bytes, sha256 964566f958dbee800d2e9961cb438476218526f4363b5fe550b9ea962efe584b
#   map.pgm: 147508 bytes, sha256 57eaad9291fcf02e068cbcd1874990694838a74a3304755bae1bd7b726c4522f
# Rules of the import (the cells' tests, obstacles, starts): docs/maps.md of hexswarm.
#
# What the import noted:
#   cells of 0.231 m radius: the motion level's bodies, speeds and sensor range scaled by 0.231 from those validated on 1 m cells
# Source: 384 x 384 pixels at 0.050 m. Cells at 0.400 m: 119 passable, 91 blocked (0 of them cut off, 0 for a lane a robot could not drive). 11 boxes of occupied pixels in passable cells.
name: turtlebot3_world
map:
  width: 14
  height: 15
  terrain:
    legend:
      '.': [1, 30]  # free ground
      '#': blocked  # occupied, unknown or cut off
    rows:
      - "##############"
      - "####......####"
      - "###.........##"
      - "##..........##"
      - "##..##.#..#..#"
      - "#............#"
      - "#............#"
      - "....#.##.##..#"
      - "#............#"
      - "#............#"
      - "##..##.#..#..#"
      - "##..#.......##"
      - "###.........##"
      - "####......####"
      - "##############"
motion:
  cell_radius: 0.23094
  robot_radius: 0.034641
  safety_margin: 0.0069282
  wheel_base: 0.057735
  max_speed: 0.11547
  max_accel: 0.23094
  sensor_range: 0.23094
  obstacles:
    - [1.55, 2.35, 1.6, 2.55]
    - [1.6, 2.55, 1.65, 2.6]
    - [1.75, 1.2, 1.85, 1.25]
    - [2.75, 2.55, 2.85, 2.6]
    - [2.85, 3.65, 2.9, 3.7]
    - [2.9, 1.2, 2.95, 1.25]
    - [3.75, 1.35, 3.8, 1.4]
    - [3.75, 3.45, 3.8, 3.6]
    - [3.8, 3.6, 3.9, 3.65]
    - [3.85, 1.2, 3.9, 1.25]
    - [5.15, 2.35, 5.2, 2.55]
robots:
  - type: robot
    count: 10
    start: [[7, 8], [6, 8], [8, 8], [6, 9], [7, 9], [5, 7], [8, 7], [5, 8], [9, 8], [5, 9]]
