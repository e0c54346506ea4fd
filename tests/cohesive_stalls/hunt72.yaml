name: hunt72
seed: 72
map: {width: 7, height: 14, explore_time: [1, 30], blocked: [[3, 0], [3, 1], [3, 2], [3, 3], [3, 5], [3, 6], [3, 7], [3, 8], [3, 9], [3, 10], [3, 12], [3, 13]]}
robots: {count: 26, start: center}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
