name: hunt39
seed: 39
map: {width: 9, height: 9, explore_time: [1, 30], blocked: [[2, 0], [2, 1], [2, 2], [2, 3], [2, 4], [2, 5], [2, 7], [2, 8]]}
robots: {count: 15, start: center}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
