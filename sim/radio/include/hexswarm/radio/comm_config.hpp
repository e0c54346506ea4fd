#pragma once
// The radio's settings (the scenario's comm: section): who hears whom and how knowledge travels
// (docs/model.md). Its defaults are those of the scenario's schema, which the reader fills them from; a
// test checks that the two agree.

namespace hexswarm {

enum class Share { Network, Global };

struct CommConfig {
  int range = 1;
  int hop_latency = 0;
  double loss = 0.0;
  int hello_timeout = 5;
  Share share = Share::Network;
};

}  // namespace hexswarm
