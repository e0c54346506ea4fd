# A RoboCup Rescue city laid out as hex cells, made by:
#   hexswarm import rcrs sakae/map/map.gml --scenario sakae/map/scenario.xml --civilians buried --fires spread --fire-starts 10 --config sakae/config --name sakae_disaster --out sakae_disaster.yaml
# from the map map.gml (sakae/map/map.gml, 3964882 bytes) and the scenario scenario.xml (sakae/map/scenario.xml, 23033 bytes).
# The RoboCup Rescue maps and scenarios (github.com/roborescue/rcrs-server) are Copyright (c) 2017-2021,
# RoboCupRescue, under the BSD 3-Clause License: keep this notice and that licence with copies.
# Rules of the import (cells, explore times, agents, tasks): docs/rcrs.md of hexswarm.
#
# What the import noted:
#   dropped 32 parts cut off from the largest: 109 cells (59 in buildings), now blocked; a smaller --cell keeps narrow streets open
#     the parts dropped: 30 cells from (730, 671) m; 22 cells from (1170, 117) m; 8 cells from (1015, 680) m; 8 cells from (660, 637) m; 7 cells from (660, 1243) m; and 27 smaller
#   agents placed in a dropped part, started on the nearest kept cell instead: 1
#   tasks and civilians not imported, their area lying in a dropped part: 1
# Areas: 626 buildings, 1182 roads, 0 spaces. Cells: 5352 road, 5848 building, 7100 blocked (109 of them cut off).
name: sakae_disaster
map:
  width: 122
  height: 150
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
      - "######################################################################################################.#hh################"
      - "########################################################################################f.f###########.hhg################"
      - "############################################################################.#fh########h..h#######fhg..hh################"
      - "###################################################.............####ggfgghg..fh#########h.#g#######hhf.e##################"
      - "##############################..##gf##......hhh#hhhg........#...#####h.h####...gh#########.gghhh####gf#.####ff############"
      - "###################..##gghhhh..##gh###.....hhhh#hhhg..###.#.#..########hghh#.############..g#.#g######..hhhhh#############"
      - "########..eghhhhhhh..#########....hgfgg....fhhhfghgg#..###.#....#######...##..###f#####hhg.g#.######....##################"
      - "ghhhhhhg..hhhhhhggd..g########.###h#hh#....#######ff...##.#.#...#######f#hh#.fhhhg########.......##f#f#.hhhg##ghf#########"
      - "hhhhhhhh..####hh####..h#######..#######....#ggg#ghhh...###.#.#..#######ggghh..######fgeggg.fghg#hhhhh#h.#hhh##ghh#########"
      - "hhhhhhhh..###fhg##h..fg#######..hhh#hhg....e####hhgg...###.##...###gg##h#hhf.#####ghhh#hhf.hghfg#h#hf#f.ghhh##ggf#########"
      - "ghhhhhhhf..###hh##f#..h########.fhh#fhh.....gghg#####..###.###..ghhghh#ggghh..#####hhhgghh.#ggghh#gff###..........########"
      - "ggf######.ghh#hg##f..#########..hhh#hhg....ghhh#gggh...###.##...hhghhf#h#hhg..#####ggg##.#.#............##.ffgggg#########"
      - "#########..########f..fg#######.########....hhhh#hhhg...##.#.#..#hh#hh#fg#gf#.##............####.#gg#hhf.hhhh#hhh#########"
      - "f####.....########g..#hh######..gg#g###....#hhhgghhh#..#........##.............###fffggggg.#hhghhghhghh.#hgggfff##########"
      - "#h###......########g..ghg######..h#f####....fgf###..................#####.###.#hhgghhghh#h..ghhfgfhhfhhf.#f###############"
      - "g####...#.#ggghhg#f#..hh#######.eg#.##.......................#..ghhhhg##hh##..ghh#hhghhg##.##########gg.#hg###############"
      - "#hhhh#...#.ghhhhh##g..#.##...................#.#egggh...#...##...hhhhh##ghh##.#ggf#########.ggg###hhhhhg.gh###############"
      - "ghhgf..##..##....................#f##fg#....ghhfhhhhg...##.###..########gf###.###fhg#fgg#f.#########ggg#.hhhh#############"
      - "##.................#..#eg##hghh..ghh##hg....#hhh#hhhh...###.###..ghhh########..###hh##hh#hg.fgghhh##gggf.fggge############"
      - "......###..####hh#fg..h#g#gh##g..hhg##g#....ghhghhhhg...##.###...hhh#########.####f##fffef#.##.....#####.#################"
      - "####hhhh##.####ghh#h#..gg##hg###.ef#####.....hhh#hhhh#..###.###..fg########.........##.f###.egg#####gghh.fhhh#hhhg########"
      - "####hhhh#..####gg##g..g#g##ef##..#######....#########...######...fggf########.#fgghh#gfe###.hhg####ggf##.hhhhghhh#########"
      - "####ghhh##..#########..h##gh#hhg.########....####hhhhg..###.###..ghhh########...hhhhgghggg..#ggghhg###fg.#hhh#hhhg########"
      - "####hhhhh#.#########..#e###......#######....#####hhhh#..###.##...ggg#####ggg#..e#####hg####.###hhh#hhhhg.fgf##....########"
      - "####ghgggg..##.............#ffgf.#hhh####....fggg####f...##.###...hhh####hhhg#.#gggggfg#hhh..gg##.#...............########"
      - "#.............#.##gg#..hhg#ghhh..ghh##gh.....hhh#hhhh#..###.###..gggeghhghhh#..#######........................##.#########"
      - "#.######gg..hhghhgghh..ggg###ggg..##gg#hg....ghhhfhhhh...#....#...ggf#gge#.......................####fg##.g##h##hh########"
      - "#hhh###ghg..hghhg#gg#..#########.dgghggh.....hhhfhhhhf...............................####ff.#hhhhh#hhhfg.f###h#ghg########"
      - "##hhgfghhh#.gh#gggghh..dggg##ghh..hghh#hh....##...........................###e.#gghfgh###hhf.hhhhgg#hhh#g.h##gf###########"
      - "####gf####..##ghhhhhg..hhhf#ggge............................###..#fggf#g#.ggg..fgf##hg##ghh.####gg#hhhgg.#gghh############"
      - "####gh###hf.###hgg#gf...#........................##fgge..##.####..ghhh#g###hhg..#########f##.#...hg#####g.##hhg###########"
      - "##.#gf##f#.........................#ffggg....fhhhg#hhh...######...hggf#g###hh..#####f###fgg#....gh#######.################"
      - "##......................fgg#egghg.ghhghhhf....hhhh#ghhg..#######..fggh####.#gh..hhhhh#ghhhhh.###########f.ghhhg#gg########"
      - "#........#..egg##gghh..ghhgh#ghh..hhh#hhh....#hhhg####...#######..#.......ggfe..hhhhh#hhhhhf.ghhh######h..hhhh##hg########"
      - "###.##hhhhg..hhg#fhhh#..hhhghhghg.fhhhghhg....gg##ffhhg..#######..fghgggg#.hg#..ff#########f.#hhhh#####gf.d#.......#######"
      - "##hh#fgff##.#hh######..#hgggf###..#######....#hhhhfhhh...#######..hhg#ghh##g#g.#ghhhh#hhhhgg.d#.##............##gg########"
      - "##ghh#fe###..hhgfg####..####f####..###ghhg....ghhhh#hhh..#######...####hhh#hhh..gggf##...........##.#dggg.fhhgg#ghg#######"
      - "##hh#hh#gg#.####h#####..hhh#f#gg#.gh##hhh.....hhhhgghg#..#######..##fff.#.............###fgg.fhhh#hhh#hhg.hhgh############"
      - "##f###gg#hh..#hhhhfggg..gg##hhghh..hh##hhg.....###........................#####.#gghh##h#gff#.hhhghhhgghh########hg#######"
      - "##hhhhf#gge..##hhghhh...h##hgfgge.###....................####.##..egghhf#ggghg..ghhhh#gh####.############.#hhghhgh########"
      - "###hhhg#ggh#.##ggg#ff#.........................###gg#hh#..###..##..######hhhhh#.#hhgg##hfh###.ghhhhhf#####.ghh#hghh#######"
      - "##gggg###.#..................####..gggghhg....fhh#hgfhg...####.#...hhhh##hhhhg..#####fgh#h##..hhhhhhfhhhg.fgggghgg.#######"
      - "###................##f...hhg#g####.ghhghhh.....hhfgh#hh...#######..ggggf#ghhhh#..hhhhhghghhhg.####fgghhhh#.hggef##.#######"
      - "##....####f..###fhghhg..ghh##h###..####ggg....#hh#hh#hh...####.#...ghhhh#hhhhh#.#hhhhh#h#hhh#.gggf###..............#######"
      - "###ghh#hghhf.####hhghh#..####gfhh..#####fg#....ghgef#ghf..#####.#..fhhhhfghhhhg..fff.#####.........................#######"
      - "###hhhgh###..####hg###...hhh#g#gg..hhg#hhg....#hh#######..##.#.##...gggg#ff.#......................................#######"
      - "###ghhghgghg..ghf##ghh#..f#######e.#hh#ghh#....########....##......................................................#######"
      - "#####g######..hh###hhh...hhhhfhhh..ghg#f##......##..............................................................##.#######"
      - "###fhhg#gfgg..ghg#fhhh#..ghgg#gggf..f##.............................................................######fgggf.fgg#######"
      - "###hhh#hhhhg.#gg#e#.##................................................................#######.dggh#fhhhhh#hhhh##hhg#######"
      - "####ggf##.................................................................#..###.#gh#hhghghhh#.hhhh#hhhhhfghhhg.ghh#######"
      - "###...........................................................###....hhhg#hhhg#..ghhgh#hhghhf.######hhhhh#hhhh#.hhh#######"
      - "####.............................................####f##...#######..ghhhh##hhh##..hhghhfhghhh#.#####ghhhgfef##############"
      - "###.................................####.##.....ghh#gg##..#######...hhhhg#ghhg#..ghhghghh#ff#.######..........#.ggh#######"
      - "####.................##...#ggghhhh#.fg##hhh#....ghhh#g###..#######..#######hhh##..gfe####.........#####fggg#ggg#fhhf######"
      - "###.....####..fggghhg##..#ghghhhhg..h##fhhf.....########......####..gghhh#ghhh##.....##.##ggg#.ghhhhhhhhhhfgggg.f#########"
      - "#####gggghfgg..hhhhhgg##..#########.#hgfhhg#....#ggh#ghh#..##...##...hhhhg#hhhf#..hhh#fhhghhhg..hhhhhhhhhgg######f########"
      - "####ghhhgh#h#.fhhghh#hh...hhh#####..fg######....ghhgfhhh...###..##..fff########..#ghh#hhh#hhh#.ff##############.f#########"
      - "#####hhhghg#f..hhgff#ghg..##g#f####..hh##ghh....#hhh#hhhf..#####.#....................#gggghhh.#################....######"
      - "########gf###.#gg#ghg###..hhfhg#gg#.fhf##hhf....fgff####...#####.#.........#fgg#..#.......#fgf.fhh##############....######"
      - "####ghgggh###..ghh#hh###..#hh#hh#hh..######.................####.#...ghhfhhh#hhh..ghgf##........#.##############.fff######"
      - "########hg###..hhfghh###..#f##.....................##dggf..#####.#...hhh#hhgghh#..hhh#ghge##......##############ghhf######"
      - "#####hh.gh####.#.#...................#.####g#....hhhh#hhh...#.....#..gggff###ggg#.#hhh#hh#hhhg#......###########.hhh######"
      - "####...................#..efggghhhg.#hh#hggh....#hhhg#hhg..#.fhh....#ggh########..fgge#hhfhhhg.#hg#....#ff################"
      - "#####......###.#fgffg###...hhhh#hhh..ghghh#h#....#####ghh#..#.hhf.#..gggg########.###f#hh#hhhh#.ghggg......fgggf.ff#######"
      - "####fhh#hghhh..ghh#h####..ghhhhggg#..gg#gg##....#########..###gg.#...ggh#hhh####..fhhh#hh#hhhh..hg#ggg#.............######"
      - "#####hhhghghhg.#hhg#h####..hhhhfghh#.######g#....#hhhgghh#..#.....#..fhhh#hhfghhf..hhgeff###.........................#####"
      - "#####hhf##hhg..ggg#ggghh..fgfg##ggg..###f#gh#....ghhh#hhh...###...#..gggeff###..........................##fg#.###...######"
      - "#########h#ggg..ghh#h#hh#..###h#ghhg.###gf#hg....#hhhh#hgf..#.###.#........................########.hhhhhhhhf.fhhhgf######"
      - "#####hhghg####.fhhgggghh..#hhgh#hhh..gh#h##h#....e#.#.......#........####fggggg##.##fggghhhhhhhh##.fggf#####.#hhhhhh######"
      - "#####fhh#h#hhh..hhh#h#hhg..hhghf#hgg..##....................#.#####...############.##hhhhhhhhhhhg##.#########.ghhhhhf#####"
      - "#####hhgggghhg.#ggg#fe##...#........................#.##f#..#######..############.##ghhhhhhhhhhh############.#hhhhhh######"
      - "######gg#f####.........................##.##g#....hhghh#hh...#######..############.##hhhhhhhhhhhg###########.#hhhhhhg#####"
      - "#####.......................##egg#gf.#hhghggh....#hh#hg###..#######..#############.##ggf####################.#############"
      - "######..........dff#f#fhh..fhhghhghh..ghghh#hf....ggg######..#######..############.#########################.ghhhhhhg#####"
      - "#####fgg#hhhhg..###g##hhg..hhh#hh#hg..ff###fg....#fgggghhg..#######...##########...#fggggghhhhhh###########..hhhhhhh######"
      - "######hhhghhhh#.####g###g#..hhh##fgg..####h##f....fgf######..#######..############.#ghhhhhhhhhhhh###########.hhhhhhhh#####"
      - "#####fhhfhhhhf..####hhgg#..fgg#gfhhg..##fgghh#....hhhfghhh...######...############.#hhhhhhhhhhhh###########.#######f######"
      - "######ggg#hhh#g..hhggg#hhf..hhhghfgg#.fhhhhghh....#hhh#hhhf..#######..############.#hhhhhhhhhhhhh####........hhhh#hhh#####"
      - "######hhg##hgh..fhh#ffhhh..ghhghghhh..hhhgghhg....f.#........#######..############.ghhhhhhhhhhhhg##########.ghhhgghhg#####"
      - "#########fh##gh..hhhgh#gf#..hhh#hghhf..ff#...................#######..#############.hhhhhhhhhhhhh##########..hhhh#hhh#####"
      - "######g#hhhfhhf..hhghgfgg...#.....................###fggg##..#######..##########.#.#hhhhhhhhhhhhg##########.hhhhg#hhg#####"
      - "######ghfhhfgf#....................##..#ff##fh.....ggggff##...######...##########.#.fhhhhhhhhhhhh##########.fhhhh#ggg#####"
      - "######.................###..hhghhhhhf.fhhhg#hg....####ff###..#####.#..###########..##hhhhggggf############.###.......#####"
      - "######....##egg..ghh#hhhgh..ghhg####g..hhhgg#g#....ghh#h###...#####.#..##fggghhhf#..##############....................####"
      - "######hhhhh#hhh..hhhghh#f#..hhghghhhg.#gg#####....#hhhgg###..#.###....###gf#.#####...................................#####"
      - "#############hh#.gggfff###..#gghg#ggg..ghhhh###....ghgfh#hh..........................................................#####"
      - "############ff#..####eghhg..fghhgh#hg..hhh#h##.....#.##.................................................#..fggggghhhg#####"
      - "#######hhhhh####.#fgg#hhhh#..hhhghghh#.fff#....................#####........................##f#fggg#ghhhg.ghhhhhhhhh#####"
      - "######ghhhhh#gg#.ghhg#hhgg..fgf...............................................#..#..ghhh#hhhhh#ghhhh#gggg..hhhhhhhhhg#####"
      - "#######hhhggeggf.......................................................#####hhghhhg.#hhhgghhhhh#hhhhf#ffg#.f##############"
      - "######.............................................#####fgg#...........####gh#hhhh..ghhh#ggggge######hhhg.################"
      - "#######.................................#f##ggg.....#####hhh..#######...####hh#####..hhhhfgghhhh#hhhgfhhh..fgggg#hhhh#####"
      - "#######..................#...ggghg##h#.ghgghhhh....######hh#..#######..###fghghhhh#.fhhhfhhhhhh#ghhh#hhh#.ghhhh#ghgg.#####"
      - "#######......###..gghhghhhg..ghhhh##hg..hh#hhg##....#####ggg...#######..ghhhhhghhhg..hhhhfhhhhhh#hhhh#gf#.#####.......####"
      - "#######ghhhhhhhg.#hhhh#hhh#..hhhhg####.fhhghhgg....####hhhhg..#######..#hhhhhghhhh#.#hhgfgggf###.....................#####"
      - "########hhhhhhhh#.ggggg####...hhhh#ggg..g#####hg....###ghhhg...#######...fff####......................................####"
      - "#######ghhhhhhhg..hhh#h#hhf..hhhhhghhg.#hhhghhh......##ggf#..................................................###..#e#.####"
      - "########hhhh###f#.fhhgggghh..#hhhhghhh..ghghggg..................................................#fgg##fg.ghhhhh#..#hh####"
      - "#######fhhhfghhh..hhh#.#hhg..ghhhh#hhg..........................................###..gggg#hhhhg.hhhhg##g.#hhhhh#..##hh####"
      - "########hhhh#hhhg.#hhg#.ghg...##.........................................#gggh######.#hhhhghhhh.ghhhg#hh#.ggf####..#gh####"
      - "########hhhf#ggf........................................................ghhhhgeghh#..ghhhg#####.##ghghh#.##ghhhhhhh#hh####"
      - "########..............................................fggggg...#######..#hhhhh#hhhg...hhhhghhhh.hhghh#hh.###hhhhhhhgfgf###"
      - "########........................#..fgg..fggghhg......ghhhhhh#..##...##..ghhhhh#hhh##.fff##gggg.egf#......##hhhhhhhh#hh####"
      - "########............######ge..hhhhhhhhg..hhhhhhhf....hhhhhhhg..##....#...hhhhh#ghhh#............###.#ggg.##ghhhhhhhhfhh###"
      - "##########fg##hhf.fhhg###fh..#hhhhhhhh#.ghhhhhhh....#hhhhhhh#..#.....#..fhhhhh######.fgggfg###.hh#hhghh.#f#hhhhhhhh#hhf###"
      - "#########hhhh#hhh..hhh####hg..ghhhhhhhh..hhhhhhhg....ghhhhhhh...#.##.##..hhhhhg#####..hhh#hg##.e##gggg##.hgghhhhhhhh#hh###"
      - "########ghhhg#hhg..hhh#####...hhhhhhhh#.ghhgghhh....#hhhhhhhf..#..##.#..#hhhhh######.fhhh#####.###hh###.gh#hhhhhhggfghg###"
      - "#########ggf##ghh#.ghhf#####..fg##g####..####fhhh....ghhhhhhh...#.##..#..ghhhhg#####..hhh#ghhh.ghhghhgh#.hf######.......##"
      - "############f#hhg..#########..hhhh#hhh#.#hhhghhh#....hhhhhhhg..#.##..#...hhhhh######.#hhh#hhg##ggf#.............#.########"
      - "#########hhhhhd###.#fgggghhh..#hhhhhhhh..gh#h#ggg....fhhgggf#...#..##.#..fgggf######..#.............###.fgf##h#hh#.##ff###"
      - "#########hhhhf###..hhh#hhhhg..ghhh#hgge..hhggfg##.......................................##fgg.fh##h#fg..hh###gghh.ghhhh###"
      - "#########ghhhh#hhg.#hhhghhhh...gggg####..................###fe...........##f#.#ggghhf.ghhhghhg.hg#fgegf.ghf##g####.hhhhg##"
      - "#########hhhhgghh..fgge##...................##fgg...#ghhhhhhh........##..hh#hh#hh#hh..gfg######ggghhhh.#hh###g#hh.#hhhh###"
      - "###########.#....................###fggf.fhgghghhg...#hhhhhhhg..####.##...hhggg###ghg.##gh####.hh#hhhh#.gg######...fff####"
      - "#########............##gffhh..ghhf#hhhh..hh.hfggg#...hhhhhhhh...#######..ggghghhhghh..##f####.................#####ghhh###"
      - "#########.#.f##ghh..hhgggh#hg..hhh##hggg..hg##ghhh...#hhhgfghh..#######...hhgghhhhghg.....####.#ff##gh.#g#h####hhg.ghhhh##"
      - "#########ghhg##hhf.#hh#h#ghh..d###...###..#.##hhhg...ghhggggh#..#######..e##..........ghg#ghhf.hhh#ghf.h#gh###ghh#.gf#####"
      - "##########gf###fgg..ghh##h#gg..gh#g#gghh..hh.##gg#...#hhh#hfhh...######...###f#gg#fhg..hh##hhh.#####hg.g##hf#####f.###hh##"
      - "###########ggh#ghg.####g#hgh#..###hgg##f.fhggghhhh...fhhgggfge..######...#hhhgghh#hh#.######hg.fe#fgg.#g#gh##ghhhg.gg#hh##"
      - "############hhgfhh#.ghh#hg#hh..ghhgghghh..hh#ghhhg....##..................ghhg#####g#..ff#hf####h#fhh#.h##hg##hhhh##h#ghf#"
      - "###########ghh###f..hhhgghghf..hhghgghgg..f#..........................#...##fggg#hhhf..hghh#hh.hg#hhg.f##f#######.......##"
      - "############hhh#hh..#hh#hgfgg..##.....................####f##g#..##.#.##..ghhhhhghhhh..ff#.##..............#.#.####.gggg##"
      - "###########fhgffgg..#.....................##ff#ggh...#hhh#h#eg...######...hgggf###.....####ffg.####gg.#####..hh###.#######"
      - "###########.....................#.f##gghf.ff#hggg##...ghhgggggf..#.....#........###fg..ghf.ghhg.####g#.#hhhh##hhhhg.hh####"
      - "##########..........#########..ghhgh#hhh..h#ghhhhh....hhhghhhh...#....#...ghh###eg#hf..hhgg###.d#####.#hhhhh.gg#hh.#hhhgf#"
      - "############.fg#ghg..hhhh#hhh...hhh#gfhhg..g#hhhhhg...#hhghhhhg........#..#hh####hg#f#.ghghh###.######.ghhhhg.hgggg.fh#hh#"
      - "##########hhhhg#hh#..hhhh####..ghhgg#hhh#.#######fe...ggg#hhhh...#.....#..hhh####h#hh..###########fgg..fhhhf####ghg.hgghg#"
      - "################fhg..gggg##hh...ggg#g#ggf..##ghghhh...#hhfghhhg...#....#..#ggfghggghh..#hh#h###.fg####.###f#####fhh.#h#hh#"
      - "###########hh##fgg#.#######hg..#hhhg#fgg#.###hhhgge...ghh#hhhh#..#.....#..ghh#hh#h#hh..hhh#fh##.hghhh#.###.#####f.#......#"
      - "###########gh#hhhgg..###f##ggf..hhhghfggg..##..........hhgfhhhh...#..###...hhhghhggghg.#hh#g#f#.fg##......................"
      - "###########hh######..hhhf#ggg#.##.#..............##...fhh#hhhhg..#.#####..fgg#gf#.###........................####.f.#hhhg#"
      - "############.#ghhhg..##...............####.fghfghhh....gff#####...#..........................##.df##gg#.##hhhhg#hhhf.#####"
      - "###########................##..#########e..hhh#hhhh..........................#.##fggg#.ghhhgghg.hh##hh.###gggg#gggf.#h####"
      - "###########......##..fgg##fhh#..fgggh##hh#.fhhgghhgf......####f...#######..ghfhhgghhhh..hhhh#hh##f##gg#.#####f######.hh###"
      - "##########dgg#hhf#g.#hhf##hhg..#hhhhhhhhg..gf####gg...#hhhhhhhf...######...hghhh#hhhhf.#####e##.######.#hhfhhh##ggg##hg###"
      - "##############ghh#e#.ghh#####..#hhhhhhhhh#.#hhg##fhg...ghhhhhhh#..#######..fh#########..ghh#####.######.gh#ggge#ef########"
      - "###################.#hhg#hhh#..hhhhhhhhhh..ghh###hh...#hhhhhhhg...##...#...ggggg#hhhhg.#hgg####.ghhhhh..........##########"
      - "####################.fgg#hhhf..ghhhhhhhhh#..hhh###hh...ghhhhhhh...##...##..#hhhhh#hhhh#.###f####.hhhggg.#gg##h#hg#########"
      - "################ghh..####hhg..#hhhhhggggg..ef####.....#hhhhhhhg...#....#...gggf####.....hggg###.#######.ghh##ggh##########"
      - "####################..######.......................#...ghhhhhhh#..##...##..........####.######f#.######..hhg###hh#########"
      - "#############################..##########..ggggfhhh#...hhhhhhhh...#....#...ggghhhhhhhh..hhh#hhh#####ff#.ghh###ghh#########"
      - "##############################gg#########..#hhh#gggg...#####......##....#..#ff#########..hhhfhhf.#hhhhh..ggf###f##########"
      - "##############################h##########..ggf#egff.....########..#....##..########hhh..ggg#ggf#.#########################"
      - "##############################h##########..ghhh#hhhf...hhhhhhhhg..##....#...hhhf###ggge.##################################"
      - "#############################gg#########..#ghhgghhh...ghhhhhhhh#..#....##..ghhh#######..##################################"
      - "#########################################..fe######...#hhhhhhhhg...#....#...hhhg#######.##################################"
      - "########################################..#h###hhh#...hhhhhhhhh#..#.###.#..fhhh###########################################"
      - "###############################################ghhg...ghhhhhhhhh....####....ff############################################"
      - "##################################################.#######ffggge..########################################################"
motion:
  cell_radius: 5.7735
robots:
  - type: fire_brigade
    count: 48
    start: [[90, 11], [91, 25], [91, 19], [76, 13], [78, 26], [63, 14], [64, 28], [110, 24], [104, 25], [103, 11], [108, 10], [114, 44], [109, 45], [99, 45], [86, 47], [74, 48], [67, 48], [9, 11], [10, 18], [4, 19], [6, 15], [10, 22], [10, 25], [5, 25], [15, 17], [20, 17], [20, 11], [21, 21], [21, 24], [16, 24], [21, 27], [53, 9], [54, 21], [56, 34], [56, 42], [56, 49], [56, 38], [55, 28], [54, 14], [53, 8], [53, 4], [57, 54], [57, 57], [57, 61], [58, 66], [59, 73], [59, 77], [59, 83]]
  - type: police_force
    count: 42
    start: [[55, 41], [59, 72], [95, 86], [32, 91], [31, 72], [29, 51], [27, 116], [27, 91], [97, 11], [99, 44], [73, 47], [94, 97], [66, 99], [95, 67], [53, 13], [39, 33], [23, 20], [5, 24], [82, 24], [83, 18], [101, 28], [108, 50], [109, 44], [110, 23], [111, 21], [114, 108], [105, 125], [89, 136], [88, 136], [89, 133], [80, 141], [69, 142], [64, 138], [59, 138], [50, 140], [36, 136], [43, 101], [33, 101], [48, 84], [47, 75], [52, 127], [51, 112]]
  - type: ambulance_team
    count: 45
    start: [[94, 61], [81, 28], [70, 93], [68, 114], [11, 74], [68, 61], [41, 110], [108, 97], [13, 66], [19, 133], [77, 23], [82, 84], [50, 101], [82, 76], [5, 50], [34, 29], [79, 41], [40, 119], [16, 31], [105, 91], [78, 20], [41, 71], [60, 77], [109, 126], [95, 125], [21, 33], [30, 61], [102, 2], [24, 45], [74, 26], [116, 127], [80, 94], [82, 17], [57, 96], [35, 37], [75, 42], [38, 64], [46, 18], [21, 80], [20, 117], [75, 105], [47, 43], [99, 9], [21, 77], [24, 19]]
civilians:
  enabled: true
  needs: {ambulance_team: 1}
  buriedness: [20, 60]
  slight: 0.4
  serious: 0.5
  critical: 0.1
  slight_damage: 3
  serious_damage: 15
  critical_damage: 100
  damage_k: 0.000035
  damage_l: 0.01
  noise_mean: 0.1
  noise_sd: 0.01
  cells:
    - [9, 81]  # building 201036
    - [12, 27]  # building 199720
    - [88, 2]  # building 193337
    - [97, 64]  # building 189936
    - [23, 14]  # building 194974
    - [93, 141]  # building 202391
    - [75, 42]  # building 190760
    - [92, 121]  # building 197334
    - [107, 64]  # building 189902
    - [9, 66]  # building 200551
    - [100, 117]  # building 197687
    - [105, 125]  # building 204589
    - [51, 22]  # building 190998
    - [76, 84]  # building 189531
    - [101, 20]  # building 192226
    - [100, 142]  # building 202755
    - [99, 108]  # building 197493
    - [5, 30]  # building 199865
    - [55, 85]  # building 187476
    - [113, 135]  # building 202863
    - [35, 127]  # building 201668
    - [112, 135]  # building 202863
    - [46, 128]  # building 201797
    - [17, 139]  # building 204043
    - [89, 14]  # building 192091
    - [21, 80]  # building 200912
    - [99, 37]  # building 190572
    - [89, 29]  # building 191423
    - [10, 107]  # building 201403
    - [118, 122]  # building 203167
    - [36, 120]  # building 201634
    - [50, 58]  # building 187365
    - [40, 45]  # building 195585
    - [21, 121]  # building 203873
    - [14, 47]  # building 200173
    - [101, 17]  # building 192277
    - [95, 125]  # building 202614
    - [103, 37]  # building 190555
    - [90, 106]  # building 197246
    - [12, 121]  # building 203856
    - [70, 63]  # building 187162
    - [92, 100]  # building 197140
    - [35, 74]  # building 195948
    - [28, 70]  # building 195832
    - [102, 8]  # building 193233
    - [79, 119]  # building 197088
    - [14, 16]  # building 199454
    - [80, 90]  # building 189558
    - [11, 71]  # building 200607
    - [50, 12]  # building 191032
    - [33, 64]  # building 195828
    - [16, 60]  # building 200382
    - [9, 40]  # building 199994
    - [78, 3]  # building 193474
    - [95, 18]  # building 192260
    - [25, 119]  # building 201582
    - [104, 98]  # building 204478
    - [11, 70]  # building 200607
    - [21, 57]  # building 200348
    - [71, 34]  # building 191147
    - [16, 132]  # building 203958
    - [107, 12]  # building 193054
    - [23, 20]  # building 199684
    - [27, 22]  # building 195084
    - [5, 62]  # building 200495
    - [19, 67]  # building 200696
    - [70, 61]  # building 187155
    - [92, 124]  # building 202504
    - [79, 118]  # building 197088
    - [44, 133]  # building 201875
    - [10, 97]  # building 201249
    - [26, 45]  # building 200138
    - [42, 58]  # building 193414
    - [10, 46]  # building 200279
    - [44, 132]  # building 201875
    - [27, 69]  # building 195832
    - [50, 137]  # building 201893
    - [71, 66]  # building 187163
    - [106, 118]  # building 204466
    - [10, 44]  # building 200241
    - [49, 141]  # building 204315
    - [79, 15]  # building 192142
    - [71, 30]  # building 191220
    - [87, 117]  # building 197371
    - [91, 57]  # building 190060
    - [7, 79]  # building 201002
    - [11, 77]  # building 200984
    - [78, 2]  # building 193474
    - [39, 37]  # building 195368
    - [54, 42]  # building 190843
    - [70, 65]  # building 187163
    - [76, 115]  # building 204438
    - [8, 85]  # building 201155
    - [17, 70]  # building 200714
    - [37, 7]  # building 194874
    - [112, 75]  # building 189760
    - [100, 102]  # building 197406
    - [19, 34]  # building 200049
    - [71, 4]  # building 191706
    - [76, 31]  # building 191271
    - [113, 39]  # building 190380
    - [76, 54]  # building 186964
    - [76, 114]  # building 204438
    - [41, 94]  # building 196391
    - [40, 78]  # building 196052
    - [70, 60]  # building 187155
    - [112, 33]  # building 190499
    - [24, 88]  # building 201138
    - [92, 93]  # building 204391
    - [86, 21]  # building 192001
    - [8, 84]  # building 201155
    - [25, 98]  # building 201346
    - [6, 66]  # building 200534
    - [16, 29]  # building 199721
    - [103, 88]  # building 189636
    - [8, 28]  # building 199886
    - [77, 113]  # building 196977
    - [118, 131]  # building 203009
    - [36, 55]  # building 195642
    - [13, 80]  # building 200985
    - [90, 42]  # building 190669
    - [4, 45]  # building 200207
    - [55, 125]  # building 201983
    - [9, 49]  # building 200280
    - [97, 50]  # building 190329
    - [33, 87]  # building 196169
    - [40, 44]  # building 195585
    - [11, 135]  # building 203992
    - [37, 110]  # building 196529
    - [100, 141]  # building 202755
    - [43, 147]  # building 204298
    - [4, 44]  # building 200207
    - [31, 47]  # building 195437
    - [75, 53]  # building 186964
    - [74, 60]  # building 187164
    - [113, 125]  # building 203099
    - [18, 9]  # building 199435
    - [77, 122]  # building 197050
    - [80, 103]  # building 196883
    - [45, 97]  # building 196395
    - [117, 121]  # building 203167
    - [41, 73]  # building 196050
    - [99, 123]  # building 202615
    - [73, 59]  # building 187164
    - [15, 132]  # building 203958
    - [44, 74]  # building 196051
    - [88, 35]  # building 191322
    - [88, 9]  # building 193339
    - [44, 119]  # building 204496
    - [101, 7]  # building 193233
    - [111, 40]  # building 190397
    - [35, 87]  # building 196170
    - [84, 10]  # building 193340
    - [42, 97]  # building 196448
    - [86, 92]  # building 189581
    - [35, 33]  # building 195366
    - [118, 130]  # building 203009
    - [71, 33]  # building 191164
    - [87, 125]  # building 202425
    - [118, 121]  # building 203167
    - [74, 116]  # building 204421
    - [50, 22]  # building 190998
    - [9, 80]  # building 201036
    - [4, 49]  # building 200297
    - [10, 96]  # building 201249
    - [45, 128]  # building 201797
    - [18, 80]  # building 200783
    - [87, 35]  # building 191322
    - [20, 117]  # building 201522
    - [99, 142]  # building 202755
    - [36, 98]  # building 196358
    - [43, 68]  # building 193431
    - [44, 110]  # building 196548
    - [27, 19]  # building 194996
    - [67, 24]  # building 191829
    - [93, 14]  # building 192422
    - [45, 106]  # building 204588
    - [19, 9]  # building 199435
    - [119, 130]  # building 203009
    - [112, 140]  # building 202919
    - [32, 74]  # building 195947
    - [85, 23]  # building 191961
    - [45, 12]  # building 191581
    - [83, 137]  # building 202228
    - [30, 28]  # building 195087
    - [48, 32]  # building 193445
    - [39, 33]  # building 195367
    - [109, 28]  # building 191547
    - [6, 37]  # building 200015
    - [72, 36]  # building 191129
    - [16, 139]  # building 204043
    - [96, 114]  # building 197599
    - [66, 23]  # building 191829
    - [22, 13]  # building 194974
    - [74, 9]  # building 191671
    - [40, 87]  # building 196276
    - [68, 30]  # building 191203
    - [47, 26]  # building 190987
    - [113, 70]  # building 189794
    - [20, 79]  # building 200912
    - [105, 107]  # building 197724
    - [55, 67]  # building 187370
    - [90, 125]  # building 202481
    - [6, 70]  # building 200641
    - [7, 78]  # building 201002
    - [7, 82]  # building 201019
    - [76, 53]  # building 186964
    - [17, 122]  # building 203839
    - [114, 64]  # building 189868
    - [51, 42]  # building 190860
    - [4, 40]  # building 199915
    - [104, 135]  # building 202795
    - [94, 140]  # building 202391
    - [35, 119]  # building 201634
    - [82, 24]  # building 191983
    - [44, 94]  # building 196392
    - [98, 93]  # building 204412
    - [34, 6]  # building 203247
    - [91, 99]  # building 197140
    - [17, 74]  # building 200872
    - [87, 18]  # building 192057
    - [42, 83]  # building 196273
    - [90, 142]  # building 202322
    - [55, 63]  # building 187368
    - [36, 42]  # building 195529
    - [16, 130]  # building 203941
    - [3, 39]  # building 199915
    - [71, 56]  # building 187008
    - [110, 123]  # building 203026
    - [47, 110]  # building 196549
    - [71, 29]  # building 191220
    - [80, 113]  # building 196938
    - [59, 146]  # building 202035
    - [94, 18]  # building 192260
    - [31, 38]  # building 195256
    - [34, 83]  # building 196167
    - [91, 63]  # building 189953
    - [82, 33]  # building 191378
    - [87, 121]  # building 197333
    - [11, 11]  # building 199497
    - [10, 11]  # building 199497
    - [50, 136]  # building 201893
    - [35, 41]  # building 195529
    - [50, 41]  # building 190860
    - [40, 42]  # building 195530
    - [88, 13]  # building 192091
    - [45, 142]  # building 204264
    - [56, 77]  # building 187376
    - [47, 31]  # building 193445
    - [52, 53]  # building 189400
    - [55, 66]  # building 187370
    - [23, 13]  # building 194974
    - [14, 100]  # building 201250
    - [41, 58]  # building 193414
    - [73, 5]  # building 191772
    - [89, 35]  # building 191322
    - [113, 38]  # building 190380
    - [91, 112]  # building 197264
    - [12, 127]  # building 203907
    - [40, 93]  # building 196391
    - [99, 9]  # building 193232
    - [32, 44]  # building 195436
    - [101, 13]  # building 192347
    - [113, 36]  # building 190482
    - [42, 118]  # building 196749
    - [103, 36]  # building 190555
    - [44, 141]  # building 204264
    - [45, 141]  # building 204264
    - [29, 33]  # building 195317
    - [5, 65]  # building 200534
    - [21, 79]  # building 200912
    - [89, 114]  # building 197266
    - [67, 29]  # building 191203
    - [70, 62]  # building 187162
    - [99, 8]  # building 193232
    - [77, 112]  # building 196977
    - [43, 63]  # building 193426
    - [89, 136]  # building 202340
    - [36, 109]  # building 196529
    - [67, 22]  # building 191846
    - [34, 18]  # building 195147
    - [59, 138]  # building 202017
    - [45, 114]  # building 196745
    - [27, 18]  # building 194996
    - [46, 96]  # building 196395
    - [29, 28]  # building 195087
    - [9, 70]  # building 200624
    - [70, 33]  # building 191147
    - [90, 79]  # building 189699
    - [19, 60]  # building 200365
    - [50, 63]  # building 192859
    - [23, 75]  # building 200748
    - [85, 51]  # building 190094
    - [99, 127]  # building 202653
    - [6, 57]  # building 200476
    - [89, 18]  # building 192074
    - [12, 130]  # building 203975
    - [100, 8]  # building 193232
    - [70, 55]  # building 187008
fire:
  enabled: true
  cell_size: 10
  needs: {fire_brigade: 1}
  buildings: {'d': 25.3, 'e': 33.8, 'f': 47.1, 'g': 65.3, 'h': 85.4}  # m^2 of floor a cell, the mean over the character's cells
  energy: 2400.0
  capacity: 1.1
  ignition_point: 47.0
  burn_rate_mean: 0.15
  burn_rate_sd: 0.02
  radiation_coefficient: 0.011
  air_to_building_flow: 0.0015
  air_to_air_flow: 1.0
  air_cell_heat_capacity: 0.004
  air_cell_size: 5
  energy_loss: 0.86
  max_ray_distance: 200
  water: 12000
  water_thermal_capacity: 20
  gamma: 0.2
  ignition_lambda: 0.000001
  random_starts: 10
