name: hunt63
seed: 63
map: {width: 13, height: 12, explore_time: [1, 10], blocked: [[0, 3], [0, 9], [1, 1], [3, 9], [4, 1], [4, 9], [5, 3], [6, 11], [8, 6], [10, 0], [10, 1], [10, 2], [10, 3], [10, 4], [11, 2], [11, 9]]}
robots: {count: 21, start: center}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
