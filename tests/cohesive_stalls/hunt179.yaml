name: hunt179
seed: 179
map: {width: 9, height: 6, explore_time: [1, 30], blocked: [[5, 1], [5, 2], [5, 4], [5, 5]]}
robots: {count: 5, start: line}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
