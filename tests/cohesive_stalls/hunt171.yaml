name: hunt171
seed: 171
map: {width: 14, height: 11, explore_time: [1, 10], blocked: [[10, 0], [10, 1], [10, 3], [10, 4], [10, 5], [10, 6], [10, 7], [10, 8], [10, 9]]}
robots: {count: 29, start: line}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
