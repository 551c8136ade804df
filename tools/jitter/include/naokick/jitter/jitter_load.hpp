#pragma once
// naokick-tool jitter: the background load during a run, made by stress-ng (Debian).

#include <string>
#include <string_view>
#include <vector>

namespace naokick::tool {

enum class Load { None, OtherCore, All };

/// "none", "other-core" or "all"; throws UsageError otherwise.
Load parseLoad(const std::string& text);
std::string_view loadName(Load load);

/// The stress-ng command line for `load`, the loop on `rtCpu` of `cpus` (the CPUs the tool may
/// use), ending by itself after `timeoutS`; empty for Load::None. Throws UsageError when
/// other-core has no other CPU.
std::vector<std::string> stressCommand(Load load, int rtCpu, const std::vector<int>& cpus,
                                       int timeoutS);

}  // namespace naokick::tool
