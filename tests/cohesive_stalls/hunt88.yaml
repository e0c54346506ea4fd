name: hunt88
seed: 88
map: {width: 12, height: 8, explore_time: [1, 30], blocked: [[1, 0], [1, 1], [1, 2], [1, 3], [1, 4], [1, 6], [1, 7]]}
robots: {count: 13, start: line}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
