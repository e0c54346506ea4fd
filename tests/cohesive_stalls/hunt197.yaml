name: hunt197
seed: 197
map: {width: 14, height: 5, explore_time: [1, 3], blocked: [[1, 0], [1, 1], [1, 2], [1, 3]]}
robots: {count: 7, start: corner}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
