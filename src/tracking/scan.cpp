#include "mrtt/tracking/scan.hpp"

#include <cmath>
#include <string>

#include "mrtt/error.hpp"
#include "mrtt/problem/instance.hpp"

namespace mrtt {

void validate_scans(const std::vector<Scan>& scans) {
  for (std::size_t i = 0; i < scans.size(); ++i) {
    const Scan& scan = scans[i];
    const std::string where = "scans[" + std::to_string(i) + "]";
    if (!std::isfinite(scan.pose.x) || !std::isfinite(scan.pose.y) || !std::isfinite(scan.pose.theta))
      throw InvalidInput(where + ".pose", "is not finite");
    validate_sensing(scan.region, where + ".region");
    const int size = measurement_size(scan.sensor);
    for (std::size_t k = 0; k < scan.detections.size(); ++k) {
      const Detection& z = scan.detections[k];
      const std::string detection = where + ".detections[" + std::to_string(k) + "]";
      if (z.size() != size)
        throw InvalidInput(detection, "has " + std::to_string(z.size()) + " values, a " +
                                          std::string(to_string(scan.sensor)) + " sensor measures " +
                                          std::to_string(size));
      if (!z.allFinite()) throw InvalidInput(detection, "is not finite");
    }
  }
}

}  // namespace mrtt
