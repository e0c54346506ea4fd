# scenarios/blocked.yaml with only its collapsed block (the wall open): what the block alone costs
# cohesive's front (docs/cohesive.md, "Walls"). Run: hexswarm compare
# studies/cohesive/blocked_block_only.yaml --runs 30 --strategies cohesive,parallel_alignment
name: blocked_block_only
seed: 1
map:
  width: 20
  height: 20
  explore_time: [1, 30]
  blocked: [[14, 14], [15, 14], [16, 14], [14, 15], [15, 15], [16, 15], [14, 16], [15, 16]]
robots: {count: 10, start: corner}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
