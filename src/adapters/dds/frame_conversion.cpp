#include "frame_conversion.hpp"

#include "bounds_check.hpp"

namespace tma::dds {

std::string check_bounds(const FrameMessage& m) {
  std::string why;
  check_chars(why, "source", m.source, IdlBounds::id_chars);
  check_items(why, "ids", m.ids.size(), IdlBounds::frame_aircraft);
  for (const std::string& id : m.ids) check_chars(why, "ids[]", id, IdlBounds::aircraft_id_chars);
  return why;
}

tma_idl::SurveillanceFrame to_idl(const FrameMessage& m) {
  tma_idl::SurveillanceFrame f;
  f.source(m.source);
  f.run(m.run);
  f.frame(m.frame);
  f.time_s(m.time_s);
  for (const std::string& id : m.ids) f.ids().emplace_back(id);
  return f;
}

FrameMessage from_idl(const tma_idl::SurveillanceFrame& f) {
  FrameMessage m;
  m.source = f.source().to_string();
  m.run = f.run();
  m.frame = f.frame();
  m.time_s = f.time_s();
  for (const auto& id : f.ids()) m.ids.push_back(id.to_string());
  return m;
}

} // namespace tma::dds
