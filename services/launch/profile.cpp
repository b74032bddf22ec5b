#include "profile.hpp"

#include "upwash/dds/participant.hpp"
#include "upwash/program/paths.hpp"

#include <cstdlib>

namespace upwash::launch {

void select_dds_profile(const std::string& profile, const std::filesystem::path& data_folder) {
  const std::string variable(dds::vendor_profile_variable());
  if (profile == "none") {
    unsetenv(variable.c_str());
  } else if (!profile.empty()) {
    setenv(variable.c_str(), dds::vendor_profile_value(std::filesystem::absolute(profile).string()).c_str(), 1);
  } else if (std::getenv(variable.c_str()) == nullptr) {
    const std::filesystem::path shipped = data_folder / "dds" / (std::string(dds::vendor_name()) + "-loopback.xml");
    if (!std::filesystem::exists(shipped))
      throw program::MissingData("the shipped DDS profile " + shipped.string() + " is missing");
    setenv(variable.c_str(), dds::vendor_profile_value(shipped.string()).c_str(), 1);
  }
}

}  // namespace upwash::launch
