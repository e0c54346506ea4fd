name: hunt214
seed: 214
map: {width: 14, height: 10, explore_time: [1, 3], blocked: [[0, 4], [1, 2], [3, 0], [3, 3], [3, 6], [4, 8], [6, 7], [7, 0], [8, 7], [9, 0], [10, 1], [10, 5], [10, 7], [11, 6], [12, 2], [12, 3], [12, 5], [12, 8], [12, 9]]}
robots: {count: 29, start: corner}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
