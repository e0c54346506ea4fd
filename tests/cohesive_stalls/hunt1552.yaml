name: hunt1552
seed: 1552
map: {width: 8, height: 11, explore_time: [1, 30], blocked: [[0, 5], [1, 0], [1, 2], [3, 6], [3, 8], [5, 8], [7, 1]]}
robots: {count: 3, start: center}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
