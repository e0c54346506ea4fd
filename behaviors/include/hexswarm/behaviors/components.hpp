#pragma once
// The shipped strategies, task allocators and pilots, registered once each (behaviors/src/components.cpp).
// To add a strategy: write it in behaviors/ (a Strategy, its option schema if it has options) and add
// one registration to that file; nothing in sim/ changes. A test or a plug-in copies this registry and
// adds its own.
#include "hexswarm/api/registry.hpp"

namespace hexswarm {

const Registry& shipped_components();

}  // namespace hexswarm
