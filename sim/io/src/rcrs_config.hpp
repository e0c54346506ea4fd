#pragma once
// rcrs-server's config files (maps/<city>/config/*.cfg): `key: value` lines, `#` comments and
// `!include FILE` (relative to the including file), a later value of a key replacing an earlier one, as
// rcrs-server's Config reads them. And the keys of theirs that hexswarm's civilians: and fire: sections
// take (docs/rcrs.md has the table).
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace hexswarm::rcrs {

// key -> value as written. Throws ImportError naming the file (and line) it cannot read.
std::map<std::string, std::string> read_config(const std::string& path);

// The civilians: keys misc.cfg gives, and the fire: keys resq-fire.cfg and ignition.cfg give, as
// (hexswarm key, value as YAML) in the sections' order; keys the files do not set are left out (their
// defaults are rcrs-server's already). `dir` is the config folder; a file it lacks is an error.
using SectionKeys = std::vector<std::pair<std::string, std::string>>;
SectionKeys civilian_keys(const std::string& dir);
SectionKeys fire_keys(const std::string& dir);

}  // namespace hexswarm::rcrs
