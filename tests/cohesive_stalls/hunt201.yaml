name: hunt201
seed: 201
map: {width: 7, height: 10, explore_time: [1, 10], blocked: [[3, 0], [3, 1], [3, 2], [3, 3], [3, 5], [3, 6], [3, 8], [3, 9]]}
robots: {count: 16, start: line}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
