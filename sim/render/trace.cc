#include "sim/render/trace.h"

#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace ropras3::sim::render {
namespace {

using nlohmann::json;

// Overlay positions are drawn as floats; storing them as floats (widened back to double in
// JSON) makes a replayed frame identical to the live one, bit for bit.
json points(const std::vector<Eigen::Vector3d>& ps) {
  json a = json::array();
  for (const Eigen::Vector3d& p : ps)
    for (int k = 0; k < 3; ++k) a.push_back(double(float(p[k])));
  return a;
}

std::vector<Eigen::Vector3d> points_from(const json& a, const char* field) {
  if (!a.is_array() || a.size() % 3 != 0)
    throw std::runtime_error(std::string("trace: '") + field + "' must be a flat array of x, y, z");
  std::vector<Eigen::Vector3d> out(a.size() / 3);
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = {a[3 * i].get<double>(), a[3 * i + 1].get<double>(), a[3 * i + 2].get<double>()};
  return out;
}

json point(const Eigen::Vector3d& p) {
  return points({p});
}

json frame_json(const TraceFrame& f) {
  return {{"t", f.time}, {"qpos", f.qpos}, {"mocap", f.mocap_pos}, {"overlay", f.overlay}};
}

TraceFrame frame_from(const json& j) {
  TraceFrame f;
  f.time = j.at("t").get<double>();
  f.qpos = j.at("qpos").get<std::vector<double>>();
  f.mocap_pos = j.at("mocap").get<std::vector<double>>();
  f.overlay = j.value("overlay", -1);
  return f;
}

json overlay_json(const OverlayData& o) {
  json j = {{"particles", points(o.particles)},
            {"step", o.step},
            {"reward", o.reward},
            {"planner", o.planner},
            {"outcome", o.outcome},
            {"note", o.note}};
  json w = json::array();
  for (double x : o.weights) w.push_back(x);
  j["weights"] = std::move(w);
  json plans = json::array();
  for (const auto& plan : o.plans) plans.push_back(points(plan));
  j["plans"] = std::move(plans);
  json r = json::array();
  for (const Reading& reading : o.readings) {
    json e = {{"value", point(reading.value)}};
    if (reading.sensor) e["sensor"] = point(*reading.sensor);
    r.push_back(std::move(e));
  }
  j["readings"] = std::move(r);
  if (o.target_belief) {
    j["target_belief"] = point(*o.target_belief);
    j["target_spread"] = point(o.target_spread);
  }
  return j;
}

OverlayData overlay_from(const json& j) {
  OverlayData o;
  o.particles = points_from(j.at("particles"), "particles");
  o.weights = j.at("weights").get<std::vector<double>>();
  if (j.contains("plans")) {
    for (const json& p : j["plans"]) o.plans.push_back(points_from(p, "plans"));
  } else if (j.contains("plan")) {  // traces before per-robot plans: robot 0's alone
    o.plans.push_back(points_from(j["plan"], "plan"));
  } else {
    throw std::runtime_error("trace: an overlay has no 'plans'");
  }
  for (const json& e : j.at("readings")) {
    Reading r;
    r.value = points_from(e.at("value"), "readings.value").at(0);
    if (e.contains("sensor")) r.sensor = points_from(e["sensor"], "readings.sensor").at(0);
    o.readings.push_back(r);
  }
  if (j.contains("target_belief")) {
    o.target_belief = points_from(j["target_belief"], "target_belief").at(0);
    const json& spread = j.value("target_spread", json(0.0));
    // Older traces kept one radius; now one standard deviation per axis.
    o.target_spread = spread.is_number() ? Eigen::Vector3d::Constant(spread.get<double>())
                                         : points_from(spread, "target_spread").at(0);
  }
  o.step = j.at("step").get<int>();
  o.reward = j.at("reward").get<double>();
  o.planner = j.at("planner").get<std::string>();
  o.outcome = j.at("outcome").get<std::string>();
  o.note = j.value("note", "");
  return o;
}

// What the overlay will look like once stored: positions rounded to float.
OverlayData as_stored(const OverlayData& o) {
  return overlay_from(overlay_json(o));
}

}  // namespace

bool same_overlay(const OverlayData& a, const OverlayData& b) {
  auto same_reading = [](const Reading& x, const Reading& y) {
    return x.value == y.value && x.sensor == y.sensor;
  };
  return a.particles == b.particles && a.weights == b.weights && a.plans == b.plans &&
         a.readings.size() == b.readings.size() &&
         std::equal(a.readings.begin(), a.readings.end(), b.readings.begin(), same_reading) &&
         a.target_belief == b.target_belief && a.target_spread == b.target_spread &&
         a.step == b.step && a.reward == b.reward && a.planner == b.planner &&
         a.outcome == b.outcome && a.note == b.note;
}

TraceFrame capture_state(const mjModel* m, const mjData* d) {
  TraceFrame f;
  f.time = d->time;
  f.qpos.assign(d->qpos, d->qpos + m->nq);
  f.mocap_pos.assign(d->mocap_pos, d->mocap_pos + 3 * m->nmocap);
  return f;
}

void restore_state(const mjModel* m, mjData* d, const TraceFrame& f) {
  if (int(f.qpos.size()) != m->nq || int(f.mocap_pos.size()) != 3 * m->nmocap)
    throw std::invalid_argument("trace frame has " + std::to_string(f.qpos.size()) +
                                " joint positions and " + std::to_string(f.mocap_pos.size() / 3) +
                                " mocap bodies; the world has " + std::to_string(m->nq) + " and " +
                                std::to_string(m->nmocap) + " (a trace of another world?)");
  d->time = f.time;
  std::copy(f.qpos.begin(), f.qpos.end(), d->qpos);
  std::copy(f.mocap_pos.begin(), f.mocap_pos.end(), d->mocap_pos);
  mj_kinematics(m, d);
  mj_comPos(m, d);
  mj_camlight(m, d);
}

void EpisodeTrace::add_frame(const mjModel* m, const mjData* d, const OverlayData* overlay) {
  TraceFrame f = capture_state(m, d);
  if (overlay) {
    OverlayData stored = as_stored(*overlay);
    if (overlays.empty() || !same_overlay(overlays.back(), stored))
      overlays.push_back(std::move(stored));
    f.overlay = int(overlays.size()) - 1;
  }
  frames.push_back(std::move(f));
}

nlohmann::json to_json(const EpisodeTrace& t) {
  json overlays = json::array();
  for (const OverlayData& o : t.overlays) overlays.push_back(overlay_json(o));
  json frames = json::array();
  for (const TraceFrame& f : t.frames) frames.push_back(frame_json(f));
  return {{"format", "ropras3-trace-1"},
          {"world", t.world},
          {"fps", t.fps},
          {"initial", frame_json(t.initial)},
          {"site_pos", t.site_pos},
          {"site_size", t.site_size},
          {"site_rgba", t.site_rgba},
          {"overlays", std::move(overlays)},
          {"frames", std::move(frames)}};
}

EpisodeTrace trace_from_json(const nlohmann::json& j) {
  try {
    if (j.value("format", "") != "ropras3-trace-1")
      throw std::runtime_error("not a ropras3 trace (field 'format' is not \"ropras3-trace-1\")");
    EpisodeTrace t;
    t.world = j.at("world").get<std::string>();
    t.fps = j.at("fps").get<double>();
    t.initial = frame_from(j.at("initial"));
    if (j.contains("site_pos")) t.site_pos = j.at("site_pos").get<std::vector<double>>();
    if (j.contains("site_size")) t.site_size = j.at("site_size").get<std::vector<double>>();
    if (j.contains("site_rgba")) t.site_rgba = j.at("site_rgba").get<std::vector<float>>();
    for (const json& o : j.at("overlays")) t.overlays.push_back(overlay_from(o));
    for (const json& f : j.at("frames")) {
      t.frames.push_back(frame_from(f));
      if (t.frames.back().overlay >= int(t.overlays.size()))
        throw std::runtime_error("frame " + std::to_string(t.frames.size() - 1) +
                                 " names overlay " + std::to_string(t.frames.back().overlay) +
                                 " of " + std::to_string(t.overlays.size()));
    }
    return t;
  } catch (const json::exception& e) {
    throw std::runtime_error(std::string("trace: ") + e.what());
  }
}

void save_trace(const EpisodeTrace& t, const std::string& path) {
  const auto parent = std::filesystem::path(path).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent);
  std::ofstream out(path);
  out << to_json(t).dump() << '\n';
  out.close();
  if (!out) throw std::runtime_error("cannot write trace '" + path + "'");
}

namespace {

// Finds the top-level "format" of the file's first JSON value without building it, stopping
// there: a trace says "ropras3-trace-1" wherever an editor put the key and however it spaced
// or ended its lines; a results file's first record has no "format".
class FormatFinder final : public nlohmann::json_sax<nlohmann::json> {
 public:
  std::string format;
  bool null() override { return next(); }
  bool boolean(bool) override { return next(); }
  bool number_integer(number_integer_t) override { return next(); }
  bool number_unsigned(number_unsigned_t) override { return next(); }
  bool number_float(number_float_t, const string_t&) override { return next(); }
  bool string(string_t& s) override {
    if (depth_ == 1 && at_format_) {
      format = s;
      return false;  // found: stop reading
    }
    return next();
  }
  bool binary(binary_t&) override { return next(); }
  bool start_object(std::size_t) override { return open(); }
  bool end_object() override { return close(); }
  bool start_array(std::size_t) override { return open(); }
  bool end_array() override { return close(); }
  bool key(string_t& k) override {
    at_format_ = depth_ == 1 && k == "format";
    return true;
  }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) override {
    return false;
  }

 private:
  bool next() {
    at_format_ = false;
    return true;
  }
  bool open() {
    at_format_ = false;
    ++depth_;
    return true;
  }
  bool close() {
    --depth_;
    return depth_ > 0;  // the first value has ended: a results file's first record
  }
  int depth_ = 0;
  bool at_format_ = false;
};

}  // namespace

bool is_trace_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  FormatFinder finder;
  nlohmann::json::sax_parse(in, &finder, nlohmann::json::input_format_t::json, /*strict=*/false);
  return finder.format == "ropras3-trace-1";
}

EpisodeTrace load_trace(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read trace '" + path + "'");
  try {
    return trace_from_json(json::parse(in));
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

void apply_sites(mjModel* model, const EpisodeTrace& trace) {
  if (trace.site_pos.empty()) return;
  if (trace.site_pos.size() != std::size_t(3 * model->nsite))
    throw std::invalid_argument("the trace has " + std::to_string(trace.site_pos.size() / 3) +
                                " sites; the world has " + std::to_string(model->nsite) +
                                " (a trace of another world?)");
  for (std::size_t i = 0; i < trace.site_pos.size(); ++i) model->site_pos[i] = trace.site_pos[i];
  if (trace.site_size.size() == trace.site_pos.size())
    for (std::size_t i = 0; i < trace.site_size.size(); ++i)
      model->site_size[i] = trace.site_size[i];
  if (trace.site_rgba.size() == std::size_t(4 * model->nsite))
    for (std::size_t i = 0; i < trace.site_rgba.size(); ++i)
      model->site_rgba[i] = trace.site_rgba[i];
}

}  // namespace ropras3::sim::render
