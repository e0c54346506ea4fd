name: hunt143
seed: 143
map: {width: 8, height: 5, explore_time: [1, 30], blocked: [[2, 1], [2, 2], [2, 3], [2, 4]]}
robots: {count: 3, start: line}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
