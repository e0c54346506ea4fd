name: hunt240
seed: 240
map: {width: 15, height: 5, explore_time: [1, 3], blocked: [[0, 2], [9, 4], [10, 2]]}
robots: {count: 4, start: corner}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
