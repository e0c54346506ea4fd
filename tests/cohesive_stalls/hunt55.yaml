name: hunt55
seed: 55
map: {width: 7, height: 8, explore_time: [1, 10], blocked: []}
robots: {count: 7, start: corner}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
