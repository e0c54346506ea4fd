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
  random_starts: 2
  whole_buildings:  # floor: m^2 its cells hold; walls: m of its outline
    - {cells: [[13, 0], [14, 0], [12, 1], [13, 1], [14, 1], [12, 2], [13, 2], [14, 2], [15, 2], [13, 3]], floor: 174.2, walls: 56.6}  # building 253
    - {cells: [[3, 1], [3, 2], [4, 2], [2, 3], [3, 3], [4, 3], [3, 4], [4, 4], [3, 5]], floor: 169.8, walls: 56.6}  # building 298
    - {cells: [[24, 4], [25, 4], [23, 5], [24, 5], [25, 5], [25, 6]], floor: 106.2, walls: 50.0}  # building 250
    - {cells: [[7, 6], [8, 6], [6, 7], [7, 7], [8, 7]], floor: 97.0, walls: 46.0}  # building 938
    - {cells: [[10, 6], [11, 6]], floor: 39.8, walls: 34.0}  # building 939
    - {cells: [[13, 6], [12, 7], [13, 7], [13, 8], [12, 9], [13, 9]], floor: 101.7, walls: 50.0}  # building 941
    - {cells: [[15, 6], [16, 6], [17, 6], [14, 7], [15, 7], [16, 7]], floor: 115.3, walls: 48.0}  # building 942
    - {cells: [[18, 6], [19, 6], [20, 6], [21, 6], [17, 7], [18, 7], [19, 7]], floor: 126.2, walls: 57.7}  # building 943
    - {cells: [[9, 7], [10, 7]], floor: 41.7, walls: 32.0}  # building 940
    - {cells: [[23, 8], [22, 9], [23, 9]], floor: 43.7, walls: 31.1}  # building 945
    - {cells: [[7, 10], [8, 10], [9, 10], [6, 11], [7, 11], [8, 11], [9, 11]], floor: 122.4, walls: 50.0}  # building 905
    - {cells: [[16, 10], [17, 10], [16, 11], [17, 11], [17, 12], [16, 13], [17, 13]], floor: 104.3, walls: 45.6}  # building 944
    - {cells: [[23, 10], [24, 10]], floor: 33.7, walls: 30.0}  # building 946
    - {cells: [[0, 12], [1, 12], [2, 12], [3, 12], [0, 13], [1, 13], [2, 13], [3, 13], [0, 14], [1, 14], [0, 15], [1, 15], [0, 16], [1, 16], [2, 16], [3, 16], [0, 17], [1, 17], [2, 17], [3, 17], [0, 18], [1, 18], [2, 18], [3, 18]], floor: 439.6, walls: 120.0}  # building 249
    - {cells: [[11, 12], [10, 13], [11, 13], [12, 13], [11, 14], [12, 14], [13, 14], [14, 14], [12, 15], [13, 15], [14, 15], [14, 16]], floor: 214.1, walls: 72.9}  # building 937
    - {cells: [[23, 12], [24, 12]], floor: 37.4, walls: 30.0}  # building 947
    - {cells: [[26, 12], [27, 12], [28, 12], [29, 12], [30, 12], [31, 12], [32, 12], [26, 13], [27, 13], [28, 13], [29, 13], [30, 13], [31, 13], [32, 13], [31, 14], [32, 14], [30, 15], [31, 15], [32, 15]], floor: 371.8, walls: 108.0}  # building 254
    - {cells: [[6, 13], [7, 13], [8, 13], [9, 13], [7, 14], [8, 14], [9, 14], [6, 15], [7, 15], [8, 15], [9, 15], [7, 16], [8, 16]], floor: 249.4, walls: 70.0}  # building 936
    - {cells: [[22, 13], [23, 13], [24, 13]], floor: 39.2, walls: 30.0}  # building 948
    - {cells: [[23, 14], [24, 14], [22, 15], [23, 15], [24, 15]], floor: 66.6, walls: 30.0}  # building 949
    - {cells: [[16, 15], [17, 15], [18, 15], [19, 15], [20, 15], [21, 15], [17, 16], [18, 16], [19, 16], [20, 16], [21, 16], [16, 17], [17, 17], [18, 17], [19, 17], [20, 17], [21, 17], [17, 18], [18, 18], [16, 19], [17, 19], [18, 19]], floor: 383.6, walls: 92.0}  # building 953
    - {cells: [[23, 16], [24, 16]], floor: 41.7, walls: 30.0}  # building 950
    - {cells: [[6, 17], [7, 17], [7, 18], [8, 18], [6, 19], [7, 19], [7, 20], [8, 20], [6, 21], [7, 21], [7, 22], [8, 22], [6, 23], [7, 23]], floor: 239.0, walls: 74.0}  # building 935
    - {cells: [[22, 17], [23, 17], [24, 17]], floor: 34.9, walls: 30.0}  # building 951
    - {cells: [[22, 19], [23, 19], [24, 19]], floor: 35.4, walls: 30.0}  # building 952
    - {cells: [[23, 20], [24, 20]], floor: 41.2, walls: 30.0}  # building 954
    - {cells: [[22, 21], [23, 21], [24, 21], [23, 22], [24, 22]], floor: 66.6, walls: 30.0}  # building 955
    - {cells: [[17, 22], [18, 22], [19, 22], [20, 22], [17, 23], [18, 23], [19, 23], [17, 24], [18, 24], [19, 24], [20, 24], [17, 25], [18, 25], [19, 25]], floor: 280.6, walls: 72.0}  # building 959
    - {cells: [[22, 23], [23, 23], [24, 23]], floor: 40.0, walls: 30.0}  # building 956
    - {cells: [[7, 24], [8, 24], [9, 24], [10, 24], [7, 25], [8, 25], [9, 25], [7, 26], [8, 26], [9, 26]], floor: 183.6, walls: 56.9}  # building 934
    - {cells: [[23, 24], [24, 24]], floor: 36.6, walls: 30.0}  # building 957
    - {cells: [[23, 26], [24, 26]], floor: 30.8, walls: 30.0}  # building 958
    - {cells: [[26, 27], [26, 28], [25, 29], [26, 29], [25, 30], [26, 30], [25, 31]], floor: 134.5, walls: 57.4}  # building 255
    - {cells: [[12, 28], [13, 28], [11, 29], [12, 29], [13, 29], [12, 30], [13, 30], [11, 31], [12, 31], [13, 31]], floor: 168.7, walls: 58.0}  # building 251
    - {cells: [[8, 30], [9, 30], [7, 31], [8, 31], [9, 31]], floor: 79.0, walls: 40.0}  # building 248
