// The world section: water, islands, obstacles, fields, named points, areas and locations.
#include "engine/world/world_loader.h"

#include "engine/world/current_loader.h"

namespace flotilla::world {
namespace {

std::string indexed(const std::string& what, std::size_t i) {
  return what + "[" + std::to_string(i) + "]";
}

std::vector<YamlValue> list_of(LayeredMap& m, const std::string& key) {
  LayeredValue v = m.get(key);
  if (!v.defined()) return {};
  return v.top().elements(m.sink(), m.child(key));
}

std::optional<NamedPoint> read_named_point(const YamlValue& v, DiagnosticSink& sink,
                                           const std::string& what) {
  LayeredMap m(LayeredValue(v), sink, what);
  if (!m.ok()) return std::nullopt;
  NamedPoint p;
  p.where = v.where();
  auto name = m.required_string("name");
  LayeredValue pos = m.required("position");
  std::optional<Vec2> xy;
  if (pos.defined()) xy = read_vec2(pos.top(), sink, m.child("position"));
  m.finish();
  if (!name || !xy) return std::nullopt;
  p.name = *name;
  p.position_m = *xy;
  return p;
}

void read_points(LayeredMap& m, const std::string& key, const std::string& kind,
                 std::vector<NamedPoint>* out, NameRegistry& names) {
  const auto items = list_of(m, key);
  for (std::size_t i = 0; i < items.size(); ++i) {
    auto p = read_named_point(items[i], m.sink(), indexed(m.child(key), i));
    if (p && names.add(p->name, kind + " '" + p->name + "'", p->where, m.sink())) {
      out->push_back(std::move(*p));
    }
  }
}

// Locations: [x, y] (named L1, L2, ... by position in the list) or {name, position}.
void read_locations(LayeredMap& m, std::vector<NamedPoint>* out, NameRegistry& names) {
  const auto items = list_of(m, "locations");
  for (std::size_t i = 0; i < items.size(); ++i) {
    const std::string what = indexed(m.child("locations"), i);
    std::optional<NamedPoint> p;
    if (items[i].is_sequence()) {
      if (auto xy = read_vec2(items[i], m.sink(), what)) {
        std::string name = "L";  // not `"L" + std::string&&`: GCC 12's bogus -Wrestrict (PR 105651)
        name += std::to_string(i + 1);
        p = NamedPoint{std::move(name), *xy, items[i].where()};
      }
    } else {
      p = read_named_point(items[i], m.sink(), what);
    }
    if (p && names.add(p->name, "location '" + p->name + "'", p->where, m.sink())) {
      out->push_back(std::move(*p));
    }
  }
}

// Islands and obstacles: {name, polygon} or a bare polygon (named island1, obstacle1, ...).
void read_obstacles(LayeredMap& m, const std::string& key, const std::string& kind,
                    std::vector<Obstacle>* out, std::vector<PolygonSource>* sources,
                    NameRegistry& names) {
  const auto items = list_of(m, key);
  for (std::size_t i = 0; i < items.size(); ++i) {
    const std::string what = indexed(m.child(key), i);
    Obstacle o;
    o.where = items[i].where();
    o.name = kind + std::to_string(i + 1);
    std::optional<PolygonSource> poly;
    if (items[i].is_map()) {
      LayeredMap om(LayeredValue(items[i]), m.sink(), what);
      o.name = om.optional_string("name", o.name);
      LayeredValue pv = om.required("polygon");
      if (pv.defined()) poly = read_polygon(pv.top(), m.sink(), om.child("polygon"));
      om.finish();
    } else {
      poly = read_polygon(items[i], m.sink(), what);
    }
    if (!names.add(o.name, kind + " '" + o.name + "'", o.where, m.sink()) || !poly) continue;
    o.polygon = poly->polygon;
    out->push_back(std::move(o));
    sources->push_back(std::move(*poly));
  }
}

void read_areas(LayeredMap& m, std::vector<NamedArea>* out, NameRegistry& names) {
  const auto items = list_of(m, "areas");
  for (std::size_t i = 0; i < items.size(); ++i) {
    LayeredMap am(LayeredValue(items[i]), m.sink(), indexed(m.child("areas"), i));
    if (!am.ok()) continue;
    NamedArea a;
    a.where = items[i].where();
    auto name = am.required_string("name");
    auto kind = am.required_string("kind");
    LayeredValue pv = am.required("polygon");
    std::optional<PolygonSource> poly;
    if (pv.defined()) poly = read_polygon(pv.top(), m.sink(), am.child("polygon"));
    am.finish();
    if (!name || !kind || !poly) continue;
    if (!names.add(*name, "area '" + *name + "'", a.where, m.sink())) continue;
    a.name = *name;
    a.kind = *kind;
    a.polygon = poly->polygon;
    out->push_back(std::move(a));
  }
}

std::optional<BaseStation> read_base_station(const LayeredValue& v, DiagnosticSink& sink,
                                             NameRegistry& names) {
  LayeredMap m(v, sink, "world.base_station");
  if (!m.ok()) return std::nullopt;
  BaseStation b;
  b.where = v.where();
  b.name = m.optional_string("name", "base");
  LayeredValue pos = m.required("position");
  std::optional<Vec2> xy;
  if (pos.defined()) xy = read_vec2(pos.top(), sink, m.child("position"));
  auto range = read_bounded(m, "radio_range_m", Bound::kPositive, true);
  m.finish();
  if (!xy || !range) return std::nullopt;
  if (!names.add(b.name, "base station '" + b.name + "'", b.where, sink)) return std::nullopt;
  b.position_m = *xy;
  b.radio_range_m = *range;
  return b;
}

}  // namespace

WorldSpec read_world(const LayeredValue& value, const std::string& default_name,
                     DiagnosticSink& sink, WorldSources* sources) {
  WorldSpec w;
  LayeredMap m(value, sink, "world");
  if (!m.ok()) return w;
  w.source_path = value.layers().back().path();
  w.name = m.optional_string("name", default_name);
  NameRegistry names("world");

  LayeredValue water = m.required("water");
  if (water.defined()) sources->water = read_polygon(water.top(), sink, m.child("water"));
  if (sources->water) w.water = sources->water->polygon;
  read_obstacles(m, "islands", "island", &w.islands, &sources->islands, names);
  read_obstacles(m, "obstacles", "obstacle", &w.obstacles, &sources->obstacles, names);

  LayeredValue current = m.get("current");
  sources->current_where = current.defined() ? current.where() : m.where();
  w.current = read_current(current, sink);
  w.wind = read_wind(m.get("wind"), sink);

  read_points(m, "recharge_stations", "recharge station", &w.recharge_stations, names);
  read_points(m, "assembly_points", "assembly point", &w.assembly_points, names);
  LayeredValue base = m.get("base_station");
  if (base.defined()) w.base_station = read_base_station(base, sink, names);
  read_areas(m, &w.areas, names);
  read_locations(m, &w.locations, names);
  m.finish();
  return w;
}

}  // namespace flotilla::world
