name: hunt129
seed: 129
map: {width: 15, height: 13, explore_time: [1, 10], blocked: [[12, 0], [12, 1], [12, 2], [12, 4], [12, 5], [12, 6], [12, 7], [12, 8], [12, 9], [12, 11], [12, 12]]}
robots: {count: 20, start: corner}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
