name: hunt66
seed: 66
map: {width: 7, height: 9, explore_time: [1, 30], blocked: [[4, 0], [4, 2], [4, 3], [4, 5], [4, 6], [4, 7], [4, 8]]}
robots: {count: 16, start: line}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
