name: hunt784
seed: 784
map: {width: 12, height: 14, explore_time: [1, 10], blocked: [[0, 3], [1, 9], [4, 5], [4, 10], [5, 2], [5, 6], [5, 12], [7, 7]]}
robots: {count: 5, start: center}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
