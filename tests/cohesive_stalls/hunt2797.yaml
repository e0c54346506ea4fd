name: hunt2797
seed: 2797
map: {width: 15, height: 13, explore_time: [1, 30], blocked: [[0, 10], [2, 1], [3, 11], [4, 9], [4, 10], [6, 6], [6, 7], [6, 9], [7, 2], [7, 7], [7, 10], [8, 0], [9, 2], [9, 3], [11, 6], [12, 7], [13, 3], [13, 8], [14, 7]]}
robots: {count: 4, start: center}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
