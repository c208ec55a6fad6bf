// The keys of a paddle and of a link, described once (name, type, range,
// one line of doc): a limb file's paddles and nominal links
// (sim/limb_description.cpp) and a config's paddles[] and leg.links[]
// (experiment/config_schema.cpp) are read, validated, written and tabled
// from these.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "common/schema.hpp"
#include "limb/limb_params.hpp"

namespace limbmpc::sim {

// A wrist's spring is explicit too: k h^2 <= I keeps it well inside its
// stability limit; I = 0.0019 kg m^2 is every shipped paddle's pitch
// inertia (models/*.xml), so at the 1 ms timestep k <= ~1900 N m/rad.
inline constexpr double kMaxPitchStiffness = 1000.0;  // N m/rad

// For any paddle type with these members (a limb file's PaddleDescription,
// a config's PaddleConfig), in the order a config writes them.
template <typename Paddle>
std::vector<schema::Field<Paddle>> paddle_fields() {
  using yaml::Range;
  schema::Field<Paddle> link = schema::field(
      schema::text("link", "", "the link it supports (a name of the limb's links)"), &Paddle::link, "required");
  link.quoted = true;
  schema::Field<Paddle> label = schema::field(
      schema::text("label", "", "its name in columns and messages (a lower-case word); \"\": its link's"), &Paddle::label);
  label.quoted = true;
  label.shown = [](const Paddle& p) { return !p.label.empty(); };
  schema::Field<Paddle> radius = schema::field(
      schema::number("radius", 0.0, Range::non_negative(), "m below the link axis in the controller's model"),
      &Paddle::radius, "its link's radius");
  radius.shown = [](const Paddle& p) { return !std::isnan(p.radius); };
  schema::Field<Paddle> wrist = schema::field(
      schema::number("pitch_stiffness", 0.0, Range::closed(0.0, kMaxPitchStiffness),
                     "N m/rad: a wrist turning the paddle with its link's sensed angle; 0: a free hinge (the paper's)"),
      &Paddle::pitch_stiffness);
  wrist.shown = [](const Paddle& p) { return p.pitch_stiffness > 0.0; };
  return schema::with_defaults<Paddle>({
      link,
      label,
      schema::field(schema::number("distance", 0.0, Range::non_negative(),
                                   "m from its link's proximal joint, within the link's reach"),
                    &Paddle::distance),
      schema::field(schema::number("stiffness", 0.0, Range::positive(), "N/m, K = k I (Eq. 3, Eq. 23)"), &Paddle::stiffness),
      schema::field(schema::number("damping", 0.0, Range::non_negative(), "N s/m, D = d I (Eq. 23)"), &Paddle::damping),
      radius,
      wrist,
  });
}

// A link of the controller's model, in the order a config writes them.
inline std::vector<schema::Field<limb::LinkParams>> link_fields() {
  using L = limb::LinkParams;
  using yaml::Range;
  schema::Field<L> name = schema::field(schema::text("name", "", "the link's name (unique)"), &L::name, "required");
  name.quoted = true;
  schema::Field<L> reach = schema::field(
      schema::number("reach", 0.0, Range::non_negative(),
                     "m along the link a contact may lie (a welded foot's heel past the ankle); 0: its length"),
      &L::reach);
  reach.shown = [](const L& l) { return l.reach > 0.0; };
  return schema::with_defaults<L>({
      name,
      schema::field(schema::number("length", 0.0, Range::positive(), "m, proximal joint to distal joint"), &L::length,
                    "required"),
      schema::field(schema::number("mass", 0.0, Range::positive(), "kg"), &L::mass, "required"),
      schema::field(schema::number("radius", 0.0, Range::non_negative(),
                                   "m: the contact surface lies this far below the link axis"),
                    &L::radius),
      schema::field(schema::number("com_fraction", 0.0, Range::closed(0.0, 1.0),
                                   "centre of mass as a fraction of length from the proximal joint"),
                    &L::com_fraction),
      reach,
  });
}

}  // namespace limbmpc::sim
