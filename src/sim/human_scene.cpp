#include "sim/human_scene.hpp"

#include <stdexcept>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

namespace limbmpc::sim {
namespace {

// The paper ragdoll (models/supine_human.xml), the template for what de Leva
// does not give.
namespace ragdoll {
constexpr double stature = 1.755;  // m: the 50th-percentile male it stands for
constexpr double mass = 86.77;     // kg, all bodies
constexpr double hip_height = 0.1;       // hip joints above the platform
constexpr double hip_half_spacing = 0.0864;
constexpr double shoulder_below_c7 = 0.08;
constexpr double thigh_mass = 12.3, thigh_length = 0.42672;
constexpr double shin_mass = 3.76, shin_length = 0.41402;
constexpr double upper_arm_mass = 2.35, upper_arm_length = 0.29;
constexpr double forearm_mass = 1.4, forearm_length = 0.26;
}  // namespace ragdoll

// Shortest decimal that reads back to the same double.
std::string num(double v) {
  if (v == 0.0) return "0";  // also -0
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}
std::string vec(double a, double b, double c) { return num(a) + " " + num(b) + " " + num(c); }

double section_scale(double mass, double length, double template_mass, double template_length) {
  return std::sqrt((mass / template_mass) / (length / template_length));
}

// Everything the text needs, computed once.
struct Layout {
  const limb::BodySegments& b;
  double s = 1.0;  // stature scale for skeletal offsets
  double w = 1.0;  // whole-body cross-section scale (trunk, head, hands, feet)
  double w_thigh = 1.0, w_shin = 1.0, w_upper_arm = 1.0, w_forearm = 1.0;
  double h = 0.0;      // hip joint height above the platform
  double hip_y = 0.0;  // hip joint centres' half-spacing
  // Landmarks along x in the pelvis frame (mid-hip at 0, head at -x).
  double navel = 0.0, xiphoid = 0.0, c7 = 0.0, vertex = 0.0, shoulder = 0.0;
  // Foot, in the foot's frame (ankle at 0, x along the shank, z toward the toes).
  double foot_x = 0.0, heel_z = 0.0, heel_radius = 0.0;
  double left_tilt = 0.0;  // rad: the welded left leg's slope down to its heel
};

Layout layout(const limb::BodySegments& b) {
  Layout l{b};
  l.s = b.stature / ragdoll::stature;
  l.w = std::sqrt((b.mass / ragdoll::mass) / l.s);
  l.w_thigh = section_scale(b.thigh.mass, b.thigh.length, ragdoll::thigh_mass, ragdoll::thigh_length);
  l.w_shin = section_scale(b.shank.mass, b.shank.length, ragdoll::shin_mass, ragdoll::shin_length);
  l.w_upper_arm = section_scale(b.upper_arm.mass, b.upper_arm.length, ragdoll::upper_arm_mass, ragdoll::upper_arm_length);
  l.w_forearm = section_scale(b.forearm.mass, b.forearm.length, ragdoll::forearm_mass, ragdoll::forearm_length);
  l.h = ragdoll::hip_height * l.w;
  l.hip_y = ragdoll::hip_half_spacing * l.s;
  l.navel = -b.lower_trunk.length;
  l.xiphoid = l.navel - b.middle_trunk.length;
  l.c7 = l.xiphoid - b.upper_trunk.length;
  l.vertex = l.c7 - b.head.length;
  l.shoulder = l.c7 + ragdoll::shoulder_below_c7 * l.s;
  l.foot_x = 0.059 * l.s;
  l.heel_z = -0.074 * l.s;
  l.heel_radius = 0.05 * l.w;
  // The heel sphere's lowest point on the platform: with the leg turned by
  // t about y, a point (a, c) of the leg's x-z plane sits at z = c cos t - a sin t.
  const double a = b.thigh.length + b.shank.length + l.foot_x, c = l.heel_z + l.heel_radius;
  l.left_tilt = std::atan2(c, a) + std::asin((l.h - l.heel_radius) / std::hypot(a, c));
  return l;
}

// <inertial> of a segment whose longitudinal axis is the body's x axis
// (medio-lateral y, antero-posterior z), centre of mass at x = com_x.
std::string inertial_x(const limb::Segment& seg, double com_x) {
  return "<inertial pos=\"" + vec(com_x, 0, 0) + "\" mass=\"" + num(seg.mass) + "\" diaginertia=\"" +
         vec(seg.inertia_longitudinal(), seg.inertia_transverse(), seg.inertia_sagittal()) + "\"/>";
}

// A leg; `right` makes it the articulated one the robot lifts, else it is
// welded to the pelvis and tilted to rest on its heel (`side` names it).
void leg(std::ostringstream& x, const Layout& l, bool right, const std::string& welded_side = "l_") {
  const limb::BodySegments& b = l.b;
  const std::string side = right ? "r_" : welded_side;
  const double y_sign = side == "r_" ? -1.0 : 1.0;
  const std::string in = "      ";
  const std::string thigh_size = vec(0.24 / ragdoll::thigh_length * b.thigh.length, 0.075 * l.w_thigh, 0.068 * l.w_thigh);
  const std::string shin_size = vec(0.225 / ragdoll::shin_length * b.shank.length, 0.05 * l.w_shin, 0.05 * l.w_shin);
  const std::string foot_size = vec(0.055 * l.w, 0.045 * l.w, 0.5 * b.foot.length);
  const std::string foot_centre = vec(l.foot_x, 0, l.heel_z + 0.5 * b.foot.length);
  const std::string leg_class = right ? " class=\"leg_collision\"" : "";
  x << in << "<body name=\"" << side << "thigh\" pos=\"" << vec(0, y_sign * l.hip_y, 0) << "\""
    << (right ? " childclass=\"right_leg\"" : " euler=\"" + vec(0, l.left_tilt, 0) + "\"") << ">\n";
  if (right) x << in << "  <joint name=\"r_hip\" type=\"hinge\" axis=\"0 -1 0\" range=\"-0.785 2.051\" limited=\"true\"/>\n";
  x << in << "  " << inertial_x(b.thigh, b.thigh.com()) << "\n"
    << in << "  <geom name=\"" << side << "thigh\"" << leg_class << (right ? "" : " type=\"ellipsoid\"") << " size=\""
    << thigh_size << "\" pos=\"" << vec(0.5 * b.thigh.length, 0, 0) << "\"/>\n"
    << in << "  <body name=\"" << side << "shin\" pos=\"" << vec(b.thigh.length, 0, 0) << "\">\n";
  if (right) x << in << "    <joint name=\"r_knee\" type=\"hinge\" axis=\"0 -1 0\" range=\"-1.824 0\" limited=\"true\"/>\n";
  x << in << "    " << inertial_x(b.shank, b.shank.com()) << "\n"
    << in << "    <geom name=\"" << side << "shin\"" << leg_class << (right ? "" : " type=\"ellipsoid\"") << " size=\""
    << shin_size << "\" pos=\"" << vec(0.5 * b.shank.length, 0, 0) << "\"/>\n"
    << in << "    <body name=\"" << side << "foot\" pos=\"" << vec(b.shank.length, 0, 0) << "\">\n";
  if (right)
    x << in << "      <joint name=\"r_ankle\" type=\"hinge\" axis=\"0 -1 0\" range=\"-0.410 0.633\" limited=\"true\"/>\n";
  // The foot's long axis (heel to toe) is its z axis; its sagittal axis is x.
  const limb::Segment& f = b.foot;
  x << in << "      <inertial pos=\"" << vec(l.foot_x, 0, l.heel_z + f.com()) << "\" mass=\"" << num(f.mass)
    << "\" diaginertia=\"" << vec(f.inertia_sagittal(), f.inertia_transverse(), f.inertia_longitudinal()) << "\"/>\n";
  if (right) {
    x << in << "      <!-- The foot only ever meets the platform (conaffinity 0: no paddle). -->\n"
      << in << "      <geom name=\"r_foot\" class=\"leg_collision\" conaffinity=\"0\" size=\"" << foot_size << "\" pos=\""
      << foot_centre << "\"/>\n";
  } else {
    x << in << "      <geom name=\"" << side << "foot\" type=\"ellipsoid\" size=\"" << foot_size << "\" pos=\"" << foot_centre << "\"/>\n"
      << in << "      <geom name=\"support_" << side << "heel\" class=\"support\" size=\"" << num(l.heel_radius) << "\" pos=\""
      << vec(l.foot_x, 0, l.heel_z + l.heel_radius) << "\"/>\n";
  }
  x << in << "    </body>\n" << in << "  </body>\n" << in << "</body>\n";
}

void arm(std::ostringstream& x, const Layout& l, bool right) {
  const limb::BodySegments& b = l.b;
  const std::string side = right ? "r_" : "l_";
  const double sign = right ? -1.0 : 1.0;
  const double r_ua = 0.045 * l.w_upper_arm, r_fa = 0.038 * l.w_forearm;
  const double elbow = l.shoulder + b.upper_arm.length, wrist = elbow + b.forearm.length;
  const std::string in = "      ";
  x << in << "<body name=\"" << side << "upper_arm\" pos=\"" << vec(l.shoulder, sign * 0.22 * l.w, -l.h + r_ua) << "\">\n"
    << in << "  " << inertial_x(b.upper_arm, b.upper_arm.com()) << "\n"
    << in << "  <geom name=\"" << side << "upper_arm\" type=\"capsule\" fromto=\"0 0 0 " << num(b.upper_arm.length)
    << " 0 0\" size=\"" << num(r_ua) << "\"/>\n"
    << in << "  <geom name=\"support_" << side << "shoulder\" class=\"support\" size=\"" << num(r_ua) << "\" pos=\"0 0 0\"/>\n"
    << in << "  <geom name=\"support_" << side << "elbow\" class=\"support\" size=\"" << num(r_ua) << "\" pos=\""
    << vec(b.upper_arm.length, 0, 0) << "\"/>\n"
    << in << "</body>\n"
    << in << "<body name=\"" << side << "forearm\" pos=\"" << vec(elbow, sign * 0.23 * l.w, -l.h + r_fa) << "\">\n"
    << in << "  " << inertial_x(b.forearm, b.forearm.com()) << "\n"
    << in << "  <geom name=\"" << side << "forearm\" type=\"capsule\" fromto=\"0 0 0 " << num(b.forearm.length)
    << " 0 0\" size=\"" << num(r_fa) << "\"/>\n"
    << in << "</body>\n"
    << in << "<body name=\"" << side << "hand\" pos=\"" << vec(wrist, sign * 0.235 * l.w, -l.h + 0.025 * l.w) << "\">\n"
    << in << "  " << inertial_x(b.hand, b.hand.com()) << "\n"
    << in << "  <geom name=\"" << side << "hand\" type=\"ellipsoid\" size=\"" << vec(0.09 * l.s, 0.045 * l.w, 0.025 * l.w)
    << "\" pos=\"" << vec(0.07 * l.s, 0, 0) << "\"/>\n"
    << in << "</body>\n";
}

// The right arm articulated in the sagittal plane (the arm scene): shoulder
// and elbow hinges about -y, the hand welded to the forearm, colliding
// through ellipsoids 1.125 times the segments' half-lengths (the thigh's
// ratio), no trunk supports.
void lifted_arm(std::ostringstream& x, const Layout& l) {
  const limb::BodySegments& b = l.b;
  const double r_ua = 0.045 * l.w_upper_arm, r_fa = 0.038 * l.w_forearm;
  const double ua = b.upper_arm.length, fa = b.forearm.length;
  const std::string in = "      ";
  x << in << "<body name=\"r_upper_arm\" pos=\"" << vec(l.shoulder, -0.22 * l.w, -l.h + r_ua) << "\" childclass=\"right_leg\">\n"
    << in << "  <joint name=\"r_shoulder\" type=\"hinge\" axis=\"0 -1 0\" range=\"-1.047 3.142\" limited=\"true\"/>\n"
    << in << "  " << inertial_x(b.upper_arm, b.upper_arm.com()) << "\n"
    << in << "  <geom name=\"r_upper_arm\" class=\"leg_collision\" size=\"" << vec(0.5625 * ua, r_ua, r_ua) << "\" pos=\""
    << vec(0.5 * ua, 0, 0) << "\"/>\n"
    << in << "  <body name=\"r_forearm\" pos=\"" << vec(ua, 0, 0) << "\">\n"
    << in << "    <joint name=\"r_elbow\" type=\"hinge\" axis=\"0 -1 0\" range=\"0 2.618\" limited=\"true\"/>\n"
    << in << "    " << inertial_x(b.forearm, b.forearm.com()) << "\n"
    << in << "    <geom name=\"r_forearm\" class=\"leg_collision\" size=\"" << vec(0.5625 * fa, r_fa, r_fa) << "\" pos=\""
    << vec(0.5 * fa, 0, 0) << "\"/>\n"
    << in << "    <body name=\"r_hand\" pos=\"" << vec(fa, 0, 0) << "\">\n"
    << in << "      " << inertial_x(b.hand, b.hand.com()) << "\n"
    << in << "      <geom name=\"r_hand\" class=\"leg_collision\" conaffinity=\"0\" size=\""
    << vec(0.09 * l.s, 0.045 * l.w, 0.025 * l.w) << "\" pos=\"" << vec(0.07 * l.s, 0, 0) << "\"/>\n"
    << in << "    </body>\n"
    << in << "  </body>\n"
    << in << "</body>\n";
}

// A trunk part from `top` (head side) to `top + seg.length`, its body at the
// middle; its centre of mass lies com_fraction of the length from the top.
void trunk_part(std::ostringstream& x, const std::string& name, const limb::Segment& seg, double top, double half_y,
                const Layout& l, bool right_shoulder_support = false) {
  const double middle = top + 0.5 * seg.length;
  const std::string in = "      ";
  x << in << "<body name=\"" << name << "\" pos=\"" << vec(middle, 0, 0) << "\">\n"
    << in << "  " << inertial_x(seg, top + seg.com() - middle) << "\n"
    << in << "  <geom name=\"" << name << "\" type=\"ellipsoid\" size=\"" << vec(0.55 * seg.length, half_y * l.w, 0.1 * l.w)
    << "\"/>\n";
  if (right_shoulder_support) {
    // The arm scene's lifted arm no longer carries it: the trunk does, in
    // the same place.
    const double r_ua = 0.045 * l.w_upper_arm;
    x << in << "  <geom name=\"support_r_shoulder\" class=\"support\" size=\"" << num(r_ua) << "\" pos=\""
      << vec(l.shoulder - middle, -0.22 * l.w, -l.h + r_ua) << "\"/>\n";
  }
  x << in << "</body>\n";
}

}  // namespace

ArmShapeScale arm_shape_scale(const limb::BodySegments& b) {
  return {section_scale(b.upper_arm.mass, b.upper_arm.length, ragdoll::upper_arm_mass, ragdoll::upper_arm_length),
          section_scale(b.forearm.mass, b.forearm.length, ragdoll::forearm_mass, ragdoll::forearm_length)};
}

LegShapeScale leg_shape_scale(const limb::BodySegments& b) {
  return {section_scale(b.thigh.mass, b.thigh.length, ragdoll::thigh_mass, ragdoll::thigh_length),
          section_scale(b.shank.mass, b.shank.length, ragdoll::shin_mass, ragdoll::shin_length)};
}

std::string human_scene_mjcf(const limb::BodySegments& b, const LimbDescription& limb) {
  const Layout l = layout(b);
  if (limb.generated.empty())
    throw std::invalid_argument("the " + limb.name + " has no generated scene (its limb file sets no `generated`)");
  const bool arm_scene = limb.generated == "arm";
  std::ostringstream x;
  x << "<!--\n"
    << "  limbmpc scene, generated: a supine " << limb::to_string(b.sex) << ", " << num(b.stature) << " m, "
    << num(b.mass) << " kg, on a red support platform, and two impedance-controlled paddles under the\n"
    << (arm_scene ? "  right arm (articulated; legs welded). Segment" : "  right leg. Segment")
    << " masses, centres of mass, inertias and lengths: de Leva 1996 (J. Biomech.\n"
    << "  29(9):1223-1230, Table 4); everything else as models/supine_human.xml, whose header explains\n"
    << "  the scene (sim/human_scene.hpp says what is scaled and how).\n"
    << "-->\n";
  x << (arm_scene ? "<mujoco model=\"supine_human_arm\">\n" : "<mujoco model=\"supine_human\">\n");
  x << R"(  <compiler angle="radian" inertiafromgeom="false"/>
  <option timestep="0.001" gravity="0 0 -9.81" integrator="Euler" cone="elliptic" impratio="1000"
          noslip_iterations="0"/>
  <size njmax="500" nconmax="200"/>

  <visual>
    <global offwidth="1280" offheight="720"/>
    <map force="0.02"/>
    <scale forcewidth="0.02" contactwidth="0.04" contactheight="0.01"/>
  </visual>

  <default>
    <joint damping="1"/>
    <geom contype="0" conaffinity="0" group="0" rgba="0.35 0.7 0.35 1"/>
    <default class="right_leg">
      <geom rgba="0.3 0.75 0.3 1"/>
    </default>
    <default class="platform_visual">
      <geom type="box" rgba="0.8 0.15 0.15 1"/>
    </default>
    <default class="support">
      <geom type="sphere" contype="2" conaffinity="0" group="3" condim="3" friction="1.0 0.005 0.0001"
            rgba="0.9 0.9 0.2 0.5"/>
    </default>
    <default class="leg_collision">
      <geom type="ellipsoid" contype="2" conaffinity="4" condim="3" friction="0.5 0.005 0.0001"
            rgba="0.3 0.75 0.3 1"/>
    </default>
    <default class="paddle">
      <geom type="box" size="0.075 0.052 0.005" contype="4" conaffinity="0" condim="3" friction="0.5 0.005 0.0001"
            rgba="0.95 0.95 0.95 1"/>
    </default>
  </default>

  <worldbody>
    <light name="key" pos="0.3 -2 2.5" dir="0 0.6 -0.8" diffuse="0.8 0.8 0.8"/>
    <light name="fill" pos="-1 -1 2" dir="0.3 0.3 -0.9" diffuse="0.3 0.3 0.3"/>
    <camera name="side" pos="0.1 -2.0 0.28" xyaxes="1 0 0 0 0.08 1" fovy="38"/>
)";
  // Platform, top at z = 0: a block under the trunk (head to hips) and one
  // under the legs (hips to beyond the feet), and the plane that collides.
  const double head_end = l.vertex - 0.02, feet_end = b.thigh.length + b.shank.length + 0.28;
  x << "    <geom name=\"platform_trunk\" class=\"platform_visual\" size=\"" << vec(0.5 * (0.02 - head_end), 0.4, 0.2)
    << "\" pos=\"" << vec(0.5 * (0.02 + head_end), 0, -0.2) << "\"/>\n"
    << "    <geom name=\"platform_legs\" class=\"platform_visual\" size=\"" << vec(0.5 * (feet_end - 0.02), 0.3, 0.2)
    << "\" pos=\"" << vec(0.5 * (feet_end + 0.02), 0, -0.2) << "\"/>\n"
    << "    <geom name=\"platform\" type=\"plane\" size=\"" << vec(std::max(1.1, std::max(-head_end, feet_end)), 0.4, 0.01)
    << "\" contype=\"1\" conaffinity=\"2\" group=\"3\" condim=\"3\"\n"
    << "          friction=\"1.0 0.005 0.0001\" rgba=\"0.8 0.15 0.15 0.3\"/>\n\n";

  // Pelvis (lower trunk: navel to mid-hip), the free body; the rest of the
  // body but the right leg is welded to it.
  const limb::Segment& lower = b.lower_trunk;
  x << "    <body name=\"pelvis\" pos=\"" << vec(0, 0, l.h) << "\">\n"
    << "      <freejoint name=\"root\"/>\n"
    << "      " << inertial_x(lower, l.navel + lower.com()) << "\n"
    << "      <geom name=\"pelvis\" type=\"ellipsoid\" size=\"" << vec(0.55 * lower.length + 0.03 * l.s, 0.17 * l.w, 0.1 * l.w)
    << "\" pos=\"" << vec(0.5 * l.navel, 0, 0) << "\"/>\n\n";
  trunk_part(x, "middle_body", b.middle_trunk, l.xiphoid, 0.16, l);
  trunk_part(x, "upper_body", b.upper_trunk, l.c7, 0.19, l, arm_scene);
  // Head: vertex to C7 with the neck (de Leva's head); the neck body is its
  // visual part below the skull and carries no mass of its own.
  const limb::Segment& head = b.head;
  const double skull_half = 0.42 * head.length, skull_centre = l.vertex + skull_half;
  const double neck_top = l.vertex + 0.75 * head.length, neck_middle = 0.5 * (neck_top + l.c7);
  x << "      <body name=\"neck\" pos=\"" << vec(neck_middle, 0, 0) << "\">\n"
    << "        <geom name=\"neck\" type=\"capsule\" fromto=\"" << vec(l.c7 - neck_middle, 0, 0) << " "
    << vec(neck_top - neck_middle, 0, 0) << "\" size=\"" << num(0.05 * l.w) << "\"/>\n"
    << "      </body>\n"
    << "      <body name=\"head\" pos=\"" << vec(skull_centre, 0, 0.005 * l.w) << "\">\n"
    << "        " << inertial_x(head, l.vertex + head.com() - skull_centre) << "\n"
    << "        <geom name=\"head\" type=\"ellipsoid\" size=\"" << vec(skull_half, 0.08 * l.w, 0.095 * l.w) << "\"/>\n"
    << "      </body>\n\n";
  if (arm_scene) {
    x << "      <!-- Right arm: the one the robot lifts. The left arm carries two trunk supports. -->\n";
    lifted_arm(x, l);
  } else {
    x << "      <!-- Arms beside the trunk, palms down; each upper arm carries two trunk supports. -->\n";
    arm(x, l, true);
  }
  arm(x, l, false);
  x << "\n      <!-- Left leg, welded, resting on its heel (the fifth support). -->\n";
  leg(x, l, false);
  if (arm_scene) {
    x << "\n      <!-- Right leg, welded like the left, resting on its heel. -->\n";
    leg(x, l, false, "r_");
  } else {
    x << "\n      <!-- Right leg: the one the robot lifts. -->\n";
    leg(x, l, true);
  }
  x << "    </body>\n\n";

  // Paddles in the limb's plane, parked below it (the trial places them).
  // The arm's have a 0.10 m x 0.07 m face (models/supine_human_arm.xml says why).
  const char* paddle_inertia = arm_scene ? "0.00041666666666666664 0.0008416666666666667 0.0012416666666666667"
                                         : "0.0009096666666666666 0.0018833333333333332 0.0027763333333333333";
  const double paddle_x[2] = {arm_scene ? l.shoulder + 0.145 : 0.2,
                              arm_scene ? l.shoulder + b.upper_arm.length + 0.13 : b.thigh.length + 0.198};
  const double paddle_y = arm_scene ? -0.22 * l.w : -l.hip_y;
  for (int i = 0; i < limb.paddle_count(); ++i) {
    const std::string& n = limb.paddles[i].body;
    // Parked below the limb, apart from each other; the trial places them.
    const double parked_x = i < 2 ? paddle_x[i] : paddle_x[1] + 0.2 * (i - 1);
    x << "    <body name=\"" << n << "\" pos=\"" << vec(parked_x, paddle_y, -l.h) << "\">\n"
      << "      <joint name=\"" << n << "_x\" type=\"slide\" axis=\"1 0 0\" damping=\"0\"/>\n"
      << "      <joint name=\"" << n << "_z\" type=\"slide\" axis=\"0 0 1\" damping=\"0\"/>\n"
      << "      <joint name=\"" << n << "_pitch\" type=\"hinge\" axis=\"0 -1 0\" damping=\"0\"/>\n"
      << "      <inertial pos=\"0 0 0\" mass=\"1.0\" diaginertia=\"" << paddle_inertia << "\"/>\n"
      << "      <geom name=\"" << n << "\" class=\"paddle\"" << (arm_scene ? " size=\"0.05 0.035 0.005\"" : "") << "/>\n"
      << "    </body>\n";
  }
  x << "  </worldbody>\n</mujoco>\n";
  return x.str();
}

}  // namespace limbmpc::sim
