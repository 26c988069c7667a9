// Plan file parsing and writing.
#include "ics/io/plan_io.hpp"

#include <nlohmann/json.hpp>

#include "ics/io/error.hpp"
#include "json_write.hpp"

namespace ics::io {

PlanSpec parse_plan(const JsonValue& v) {
  if (v.type != JsonValue::Type::Object) throw InputError("plan", "must be a JSON object");
  reject_unknown_keys(v, {"format", "scene", "steps", "version", "criterion"}, "");
  PlanSpec p;
  if (const JsonValue* c = v.find("criterion")) {
    if (c->type != JsonValue::Type::String || (c->text != "ics" && c->text != "complete"))
      throw InputError("criterion", "must be \"ics\" (the paper's) or \"complete\"");
    p.criterion = c->text;
  }
  const JsonValue* fmt = v.find("format");
  if (!fmt) throw InputError("format", "missing field (expected \"ics-plan/1\")");
  if (fmt->type != JsonValue::Type::String || fmt->text != "ics-plan/1")
    throw InputError("format", "unknown format \"" + fmt->text.substr(0, 40) + "\" (expected \"ics-plan/1\")");
  const JsonValue* scene = v.find("scene");
  if (!scene) throw InputError("scene", "missing field");
  p.scene = parse_scene(*scene, "scene.");
  const JsonValue* steps = v.find("steps");
  if (!steps) throw InputError("steps", "missing field");
  if (steps->type != JsonValue::Type::Array) throw InputError("steps", "must be an array");
  bool caged_seen = false;
  for (size_t i = 0; i < steps->items.size(); ++i) {
    const std::string f = "steps[" + std::to_string(i) + "]";
    const JsonValue& s = steps->items[i];
    if (s.type != JsonValue::Type::Object) throw InputError(f, "must be an object");
    reject_unknown_keys(s, {"disc", "to", "label", "approach", "object_pose"}, f + ".");
    StepSpec st;
    const JsonValue* disc = s.find("disc");
    if (!disc) throw InputError(f + ".disc", "missing field");
    st.disc = read_index(*disc, f + ".disc");
    if (st.disc < 0 || st.disc > 2) throw InputError(f + ".disc", "disc " + std::to_string(st.disc) + " does not exist (0, 1 or 2)");
    const JsonValue* to = s.find("to");
    if (!to) throw InputError(f + ".to", "missing field");
    st.to = read_point(*to, f + ".to");
    if (const JsonValue* l = s.find("label")) {
      if (l->type != JsonValue::Type::String) throw InputError(f + ".label", "must be a string");
      st.label = l->text;
    }
    if (const JsonValue* a = s.find("approach")) {
      if (a->type != JsonValue::Type::Bool) throw InputError(f + ".approach", "must be true or false");
      st.approach = a->boolean;
    }
    if (st.approach && caged_seen)
      throw InputError(f + ".approach", "an approach step may only come before every caged step");
    if (!st.approach) caged_seen = true;
    if (const JsonValue* pose = s.find("object_pose")) {
      if (pose->type != JsonValue::Type::Array || pose->items.size() != 3)
        throw InputError(f + ".object_pose", "must be [x, y, theta]");
      std::array<Number, 3> q;
      for (int c = 0; c < 3; ++c) q[c] = read_number(pose->items[c], f + ".object_pose[" + std::to_string(c) + "]");
      st.object_pose = q;
    }
    p.steps.push_back(st);
  }
  return p;
}

PlanSpec load_plan(const std::string& path) { return parse_plan(parse_json(read_file(path))); }

std::string plan_to_json(const PlanSpec& p, int indent) {
  nlohmann::ordered_json j;
  j["format"] = p.format;
  if (!p.criterion.empty()) j["criterion"] = p.criterion;
  j["scene"] = nlohmann::ordered_json::parse(scene_to_json(p.scene));
  j["steps"] = nlohmann::ordered_json::array();
  const auto num = detail::number_json;
  for (const auto& s : p.steps) {
    nlohmann::ordered_json st;
    st["disc"] = s.disc;
    st["to"] = {num(s.to[0]), num(s.to[1])};
    if (!s.label.empty()) st["label"] = s.label;
    if (s.object_pose) st["object_pose"] = {num((*s.object_pose)[0]), num((*s.object_pose)[1]), num((*s.object_pose)[2])};
    if (s.approach) st["approach"] = true;
    j["steps"].push_back(st);
  }
  return j.dump(indent);
}

}  // namespace ics::io
