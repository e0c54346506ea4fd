name: hunt135
seed: 135
map: {width: 16, height: 10, explore_time: [1, 30], blocked: [[0, 4], [0, 9], [2, 4], [4, 5], [6, 4], [7, 1], [7, 2], [8, 0], [8, 4], [8, 5], [8, 9], [9, 1], [10, 1], [11, 4], [14, 4]]}
robots: {count: 40, start: center}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
