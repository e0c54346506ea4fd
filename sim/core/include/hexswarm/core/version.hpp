#pragma once
// The program's version: `git describe` of the tree it was built from (a tag, commits since, the commit,
// and -dirty for uncommitted changes), or the project's version outside a git checkout.

namespace hexswarm {

const char* version();

}  // namespace hexswarm
