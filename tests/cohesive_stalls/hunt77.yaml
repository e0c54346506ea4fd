name: hunt77
seed: 77
map: {width: 10, height: 10, explore_time: [1, 10], blocked: [[4, 0], [4, 1], [4, 2], [4, 3], [4, 5], [4, 6], [4, 7], [4, 8], [4, 9]]}
robots: {count: 9, start: center}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
