# A RoboCup Rescue city laid out as hex cells, made by:
#   hexswarm import rcrs sakae/map/map.gml --scenario sakae/map/scenario.xml --clip 300,300,600,600 --name sakae_centre --out sakae_centre.yaml
# from the map map.gml (sakae/map/map.gml, 3964882 bytes) and the scenario scenario.xml (sakae/map/scenario.xml, 23033 bytes).
# The RoboCup Rescue maps and scenarios (github.com/roborescue/rcrs-server) are Copyright (c) 2017-2021,
# RoboCupRescue, under the BSD 3-Clause License: keep this notice and that licence with copies.
# Rules of the import (cells, explore times, agents, tasks): docs/rcrs.md of hexswarm.
#
# What the import noted:
#   dropped 2 parts cut off from the largest: 4 cells (2 in buildings), now blocked; a smaller --cell keeps narrow streets open
#     the parts dropped: 3 cells from (580, 552) m; 1 cell from (600, 586) m
#   outside --clip, not imported: 42 ambulanceteam, 281 civilian, 46 firebrigade, 37 policeforce, 3 refuge
#   agents placed in a dropped part, started on the nearest kept cell instead: 2
# Areas: 44 buildings, 83 roads, 0 spaces. Cells: 447 road, 439 building, 164 blocked (4 of them cut off).
name: sakae_centre
map:
  width: 30
  height: 35
  terrain:
    legend:
      '.': [1, 1]  # road or open space
      '#': blocked  # outside every area, or cut off
      'd': [4, 5]  # building, about 20-28 m^2 of floor in the cell
      'e': [6, 7]  # building, about 30-38 m^2 of floor in the cell
      'f': [8, 10]  # building, about 40-53 m^2 of floor in the cell
      'g': [11, 15]  # building, about 55-78 m^2 of floor in the cell
      'h': [16, 22]  # building, about 80-113 m^2 of floor in the cell
    rows:
      - ".#...................###..ff##"
      - "..........####eg#....ghhggge##"
      - "gggghhhf.#hhhg#hg....#####e###"
      - "hggg###..hhhgg#g#....ghhfh####"
      - "hhhghhhg..ggg####....#hhhgg###"
      - "ggg###g..ghhhh###....ghhgh####"
      - "hhh#h#hg..hhh#h##.....#.##.###"
      - "hhghggh#.fggg###.............."
      - "ggg#.#........................"
      - ".............................."
      - "........................###dfg"
      - "...........###ff#.....#####hhh"
      - "ffggg##g#.ghgghhhh....######hh"
      - "hhhh##hg..hh#hhhg#....#######g"
      - "hhhhh####.#hhghhfg....####hhhh"
      - "hhhh#fgg..ggfgg#hg....###ghhhh"
      - "hhhhhghhg.#hhhghhh.....###hggg"
      - "hhhhghhh#.ghhh#hg............."
      - "ghhhh#hhg..#.................."
      - "ff###........................."
      - ".............................."
      - "........................##ffgg"
      - "......###..#ffgggg......ghhhhh"
      - "ghhhhhhhg..hhhhhhhf....hhhhhhh"
      - ".hhhhhhhh#.ghhhhhhh....#hhhhhh"
      - "ghhhhhhhh..hhhhhhhg....ghhhhhh"
      - ".hhhhhhhhf.fhhhhhhh.....hhhhhh"
      - "fggg#####..####fhhh....ghhhhhh"
      - ".hhhh#ggh#.#hhgghhhf....hhhhhh"
      - "#hhhhghhh..ghgh###g....fhhhhgg"
      - ".ghhhghhhf..hhghggge....#....."
      - ".hhgg####....................#"
      - ".................#.f....ggghhh"
      - ".....##.#f.fhgghghhh...#hhhhhh"
      - ".ghhg#hhhh#.hh.hg##g#...ghhhhh"
motion:
  cell_radius: 5.7735
robots:
  - type: fire_brigade
    count: 2
    start: [[27, 0], [27, 1]]
  - type: police_force
    count: 5
    start: [[3, 10], [14, 20], [4, 21], [19, 4], [21, 31]]
  - type: ambulance_team
    count: 3
    start: [[11, 29], [21, 20], [27, 15]]
tasks:
  - {cell: [26, 4], needs: {ambulance_team: 1}, duration: 10}  # 1 civilian in building 187476
  - {cell: [11, 13], needs: {ambulance_team: 2}, duration: 20}  # 2 civilians in building 196391
  - {cell: [4, 6], needs: {ambulance_team: 1}, duration: 10}  # 1 civilian in building 196169
  - {cell: [7, 29], needs: {ambulance_team: 2}, duration: 20}  # 2 civilians in building 196529
  - {cell: [16, 16], needs: {ambulance_team: 2}, duration: 20}  # 2 civilians in building 196395
  - {cell: [6, 6], needs: {ambulance_team: 1}, duration: 10}  # 1 civilian in building 196170
  - {cell: [13, 17], needs: {ambulance_team: 1}, duration: 10}  # 1 civilian in building 196448
  - {cell: [6, 17], needs: {ambulance_team: 1}, duration: 10}  # 1 civilian in building 196358
  - {cell: [14, 29], needs: {ambulance_team: 1}, duration: 10}  # 1 civilian in building 196548
  - {cell: [15, 25], needs: {ambulance_team: 1}, duration: 10}  # 1 civilian in building 204588
  - {cell: [11, 6], needs: {ambulance_team: 1}, duration: 10}  # 1 civilian in building 196276
  - {cell: [14, 13], needs: {ambulance_team: 1}, duration: 10}  # 1 civilian in building 196392
  - {cell: [13, 2], needs: {ambulance_team: 1}, duration: 10}  # 1 civilian in building 196273
  - {cell: [17, 30], needs: {ambulance_team: 1}, duration: 10}  # 1 civilian in building 196549
  - {cell: [5, 2], needs: {ambulance_team: 1}, duration: 10}  # 1 civilian in building 196167
  - {cell: [15, 34], needs: {ambulance_team: 1}, duration: 10}  # 1 civilian in building 196745
