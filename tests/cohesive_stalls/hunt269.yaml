name: hunt269
seed: 269
map: {width: 6, height: 5, explore_time: [1, 10], blocked: []}
robots: {count: 4, start: corner}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
