#include "sim/tissue_scene.hpp"

#include <stdexcept>

#include "common/number_format.hpp"

namespace limbmpc::sim {

std::string tissue_joint_name(const std::string& paddle) { return paddle + "_tissue"; }

std::string with_tissue(const std::string& mjcf, const LimbDescription& limb, const std::vector<TissueSpring>& springs,
                        const std::string& label) {
  if (static_cast<int>(springs.size()) != limb.paddle_count())
    throw std::invalid_argument("tissue: one spring per paddle of the " + limb.name + " is needed");
  std::string out = mjcf;
  for (int i = 0; i < limb.paddle_count(); ++i) {
    const std::string& name = limb.paddles[i].body;
    const std::string open = "<geom name=\"" + name + "\"";
    const std::size_t at = out.find(open);
    const std::size_t end = at == std::string::npos ? at : out.find("/>", at);
    if (end == std::string::npos)
      throw std::runtime_error(label + ": no <geom name=\"" + name + "\" .../> to put tissue under");
    // The geom as it was, made stiff against the limb (the tissue is the spring).
    std::string geom = out.substr(at, end - at);
    geom += " solref=\"0.002 1\" solimp=\"0.99 0.99 0.001\" solmix=\"1000\"/>";
    const TissueSpring& s = springs[i];
    // Inertia of a 0.15 x 0.104 x 0.01 m plate of kTissueFaceMass.
    const double m = kTissueFaceMass;
    const double ixx = m / 12.0 * (0.104 * 0.104 + 0.01 * 0.01), iyy = m / 12.0 * (0.15 * 0.15 + 0.01 * 0.01),
                 izz = m / 12.0 * (0.15 * 0.15 + 0.104 * 0.104);
    const std::string body =
        "<body name=\"" + name + "_face\">\n"
        "        <joint name=\"" + tissue_joint_name(name) + "\" type=\"slide\" axis=\"0 0 1\" stiffness=\"" +
        format_number(s.stiffness) + "\" damping=\"" + format_number(s.damping) + "\" springref=\"0\" armature=\"0\"/>\n"
        "        <inertial pos=\"0 0 0\" mass=\"" + format_number(m) + "\" diaginertia=\"" + format_number(ixx) + " " +
        format_number(iyy) + " " + format_number(izz) + "\"/>\n"
        "        " + geom + "\n"
        "      </body>";
    out.replace(at, end + 2 - at, body);
  }
  return out;
}

}  // namespace limbmpc::sim
