#pragma once
// The shipped strategies, task allocators and pilots, in the order behaviors/src/components.cpp lists
// them. To add a strategy: one file in behaviors/src/ with the Strategy and its NAME_info() (name,
// description, options, factory), and one line in components.cpp; nothing in sim/ changes
// (docs/guide-own-strategy.md). A test or a plug-in copies this registry and adds its own.
#include "hexswarm/api/registry.hpp"

namespace hexswarm {

const Registry& shipped_components();

}  // namespace hexswarm
