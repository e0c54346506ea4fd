name: hunt102
seed: 102
map: {width: 8, height: 14, explore_time: [1, 10], blocked: [[5, 0], [5, 1], [5, 2], [5, 3], [5, 4], [5, 5], [5, 7], [5, 8], [5, 9], [5, 10], [5, 11], [5, 12], [5, 13]]}
robots: {count: 25, start: center}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
