name: hunt73
seed: 73
map: {width: 10, height: 6, explore_time: [1, 10], blocked: [[0, 2], [1, 3], [2, 3], [4, 4], [6, 0], [6, 2], [6, 4], [7, 0], [8, 1], [8, 3]]}
robots: {count: 19, start: center}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
