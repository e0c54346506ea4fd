name: hunt71
seed: 71
map: {width: 11, height: 13, explore_time: [1, 30], blocked: [[1, 3], [3, 4], [8, 0], [9, 3]]}
robots: {count: 3, start: center}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
