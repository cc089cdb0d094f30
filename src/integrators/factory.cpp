#include <fmt/format.h>

#include "integrators/integrator.h"
#include "integrators/photonmapper.h"
#include "integrators/volpath.h"

namespace haze {

std::vector<std::string> integratorNames() { return {"volpath", "photonmapper"}; }

std::unique_ptr<Integrator> makeIntegrator(const Properties& props) {
  const std::string& type = props.pluginType();
  if (type == "volpath" || type == "volpath_simple")
    return std::make_unique<VolPathIntegrator>(props);
  if (type == "photonmapper") return std::make_unique<PhotonMapperIntegrator>(props);
  auto names = integratorNames();
  std::string near = nearestName(type, names);
  throw InputError(props.loc(), fmt::format("unknown integrator type '{}'{}; allowed: {}", type,
                                            near.empty() ? "" : " (did you mean '" + near + "'?)",
                                            fmt::join(names, ", ")));
}

}  // namespace haze
