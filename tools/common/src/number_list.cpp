#include "naokick/tool/number_list.hpp"

#include "naokick/config/number_list.hpp"

namespace naokick::tool {

std::vector<double> parseNumberList(const std::string& text, std::size_t count,
                                    const std::string& what) {
  try {
    return config::parseNumberList(text, count, what);
  } catch (const config::NumberListError& e) {
    throw UsageError(e.what());
  }
}

}  // namespace naokick::tool
