# A RoboCup Rescue city laid out as hex cells, made by:
#   hexswarm import rcrs test/map/map.gml --scenario test/map/scenario.xml --cell 5 --civilians buried --fires spread --fire-starts 2 --name test_disaster --out test_disaster.yaml
# from the map map.gml (test/map/map.gml, 175891 bytes) and the scenario scenario.xml (test/map/scenario.xml, 663 bytes).
# The RoboCup Rescue maps and scenarios (github.com/roborescue/rcrs-server) are Copyright (c) 2017-2021,
# RoboCupRescue, under the BSD 3-Clause License: keep this notice and that licence with copies.
# Rules of the import (cells, explore times, agents, tasks): docs/rcrs.md of hexswarm.
#
# What the import noted:
#   dropped 2 parts cut off from the largest: 19 cells (18 in buildings), now blocked; a smaller --cell keeps narrow streets open
#     the parts dropped: 14 cells from (30, 19) m; 5 cells from (-22, 32) m
# Areas: 37 buildings, 58 roads, 0 spaces. Cells: 202 road, 254 building, 600 blocked (19 of them cut off).
name: test_disaster
map:
  width: 33
  height: 32
  terrain:
    legend:
      '.': [1, 1]  # road or open space
      '#': blocked  # outside every area, or cut off
      'a': [1, 1]  # building, about 5-8 m^2 of floor in the cell
      'b': [2, 2]  # building, about 10-13 m^2 of floor in the cell
      'c': [3, 3]  # building, about 15-18 m^2 of floor in the cell
      'd': [4, 5]  # building, about 20-28 m^2 of floor in the cell
    rows:
      - "#############bb##################"
      - "###b########cdc##################"
      - "###dd#######cddc#################"
      - "##ddd########d###################"
      - "###dd..................#dd#######"
      - "###c#..########.#.##...bdb#######"
      - "#####..dd#dd#d#ddcdddd#.#d#######"
      - "#####.cdcdd#dccddbdb.....########"
      - "#####.....###d####....#b..#######"
      - "#####......#bb.....###bd#.#######"
      - "#####..ccc...##.bc#####cc..######"
      - "#####.cddd#.....dd#######.#######"
      - "dddd#..####d#...#d#####dd.ddddddd"
      - "dddb#.cdddcdc#..ab####bdb.ddddddb"
      - "dd###..ddd#cddc..######cc..####dd"
      - "db###.cddb##cdb.cddddbbcb.####bdb"
      - "ddcc#..cc#####d..ddddd#dd..######"
      - "dddb..bc#######.cddccbbcb.#######"
      - "cccc#..dc######..dd....##..######"
      - "#####.cd#######.bcb.#.bdb.#######"
      - "#####..dc######........dd..######"
      - "#####.cd#######.....#.bcb.#######"
      - "#####..dc########cddc..cc..######"
      - "#####.cc#########ddd#.bdb.#######"
      - "#####..dddc######dddd..dd..######"
      - "#####.#ddd#######ddd#.###.#######"
      - "#####..bcc#########.#..cc..######"
      - "#####.....................c######"
      - "#####.......dd............d######"
      - "#######.###bdb###########dd######"
      - "########dd##dd###########dd######"
      - "#######bdb#bdb###########c#######"
motion:
  cell_radius: 2.88675
robots:
  - type: fire_brigade
    count: 1
    start: [[7, 9]]
  - type: police_force
    count: 1
    start: [[21, 27]]
  - type: ambulance_team
    count: 1
    start: [[25, 21]]
civilians:
  enabled: true
  needs: {ambulance_team: 1}
  cells:
    - [29, 13]  # building 254
    - [29, 12]  # building 254
    - [30, 12]  # building 254
    - [28, 13]  # building 254
    - [30, 13]  # building 254
fire:
  enabled: true
  cell_size: 5
  needs: {fire_brigade: 1}
  buildings: {'a': 7.1, 'b': 10.3, 'c': 15.5, 'd': 20.9}  # m^2 of floor a cell, the mean over the character's cells
  random_starts: 2
