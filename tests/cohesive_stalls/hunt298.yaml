name: hunt298
seed: 298
map: {width: 9, height: 13, explore_time: [1, 30], blocked: [[5, 0], [5, 1], [5, 2], [5, 3], [5, 4], [5, 6], [5, 7], [5, 8], [5, 9], [5, 10], [5, 11], [5, 12]]}
robots: {count: 36, start: line}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
