name: hunt60
seed: 60
map: {width: 10, height: 9, explore_time: [1, 10], blocked: [[5, 0], [5, 1], [5, 2], [5, 3], [5, 4], [5, 5], [5, 6], [5, 8]]}
robots: {count: 21, start: line}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
