#include "swarmsim/scenario/links_yaml.hpp"

namespace swarmsim {

// PLACEHOLDER until netem lands: only `default: ideal`.
netem::LinksSpec parse_links(YamlMap links) {
  netem::LinksSpec spec;
  spec.default_link.preset = links.choice("default", {"ideal"}, std::string("ideal"));
  links.finish();
  return spec;
}

}  // namespace swarmsim
