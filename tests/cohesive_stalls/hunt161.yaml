name: hunt161
seed: 161
map: {width: 14, height: 8, explore_time: [1, 30], blocked: [[11, 1], [11, 2], [11, 3], [11, 4], [11, 5], [11, 7]]}
robots: {count: 13, start: center}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
