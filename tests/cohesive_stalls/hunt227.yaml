name: hunt227
seed: 227
map: {width: 12, height: 10, explore_time: [1, 30], blocked: [[1, 3], [1, 4], [2, 3], [3, 5], [5, 7], [6, 0], [7, 0], [11, 6]]}
robots: {count: 8, start: corner}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
