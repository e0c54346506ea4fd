name: hunt284
seed: 284
map: {width: 6, height: 9, explore_time: [1, 10], blocked: [[4, 0], [4, 1], [4, 3], [4, 4], [4, 5], [4, 6], [4, 7]]}
robots: {count: 14, start: corner}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
