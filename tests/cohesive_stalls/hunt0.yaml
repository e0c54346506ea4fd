name: hunt0
seed: 0
map: {width: 12, height: 11, explore_time: [1, 30], blocked: [[1, 1], [1, 5], [2, 1], [2, 4], [3, 8], [4, 7], [5, 9], [6, 5], [7, 6], [7, 7], [7, 8], [8, 9], [9, 4], [9, 10], [10, 5]]}
robots: {count: 5, start: line}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
