name: hunt57
seed: 57
map: {width: 6, height: 10, explore_time: [1, 30], blocked: [[3, 0], [3, 1], [3, 2], [3, 3], [3, 5], [3, 7], [3, 8], [3, 9]]}
robots: {count: 3, start: line}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
