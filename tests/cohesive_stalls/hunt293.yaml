name: hunt293
seed: 293
map: {width: 13, height: 12, explore_time: [1, 10], blocked: [[9, 0], [9, 2], [9, 3], [9, 4], [9, 5], [9, 6], [9, 8], [9, 9], [9, 10], [9, 11]]}
robots: {count: 10, start: center}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
