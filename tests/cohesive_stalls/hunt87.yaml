name: hunt87
seed: 87
map: {width: 8, height: 8, explore_time: [1, 3], blocked: [[3, 0], [3, 1], [3, 2], [3, 3], [3, 4], [3, 6]]}
robots: {count: 20, start: line}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
