// Frame description helpers and checks; see frame.hpp.
#include "structures/frame.hpp"

#include <cmath>
#include <set>
#include <sstream>

#include "core/error.hpp"
#include "structures/checks.hpp"

namespace crushpad::structures {

double LoadHistory::factor(double t) const {
    if (!table.empty()) return table.at(t);
    if (t < start || t > end) return 0.0;
    if (rise_time > 0.0 && t < start + rise_time) return (t - start) / rise_time;
    return 1.0;
}

int Frame::add_node(double x, double y, std::string name) {
    nodes.push_back({x, y, std::move(name)});
    return static_cast<int>(nodes.size()) - 1;
}

int Frame::add_member(std::string name, int start, int end, const Section& section,
                      const Material& material, int elements) {
    members.push_back(
        {.name = std::move(name), .start = start, .end = end, .section = section, .material = material, .elements = elements});
    return static_cast<int>(members.size()) - 1;
}

namespace {
template <class T>
int find_named(const std::vector<T>& items, std::string_view name, const char* what) {
    for (std::size_t i = 0; i < items.size(); ++i)
        if (items[i].name == name) return static_cast<int>(i);
    std::ostringstream os;
    os << "no " << what << " named '" << name << "'; the " << what << "s are:";
    for (const auto& it : items) os << " '" << it.name << "'";
    throw Error(os.str());
}

std::string item(const char* list, std::size_t i, const std::string& name) {
    std::string s = std::string(list) + "[" + std::to_string(i) + "]";
    if (!name.empty()) s += " ('" + name + "')";
    return s;
}
}  // namespace

int Frame::node(std::string_view name) const { return find_named(nodes, name, "node"); }
int Frame::member(std::string_view name) const { return find_named(members, name, "member"); }

double Frame::member_length(int m) const {
    const auto& a = nodes.at(members.at(m).start);
    const auto& b = nodes.at(members.at(m).end);
    return std::hypot(b.x - a.x, b.y - a.y);
}

void validate(const Frame& f) {
    const int nn = static_cast<int>(f.nodes.size());
    const int nm = static_cast<int>(f.members.size());
    if (nn < 2) detail::refuse("frame.nodes (count)", nn, "", ">= 2");
    if (nm < 1) detail::refuse("frame.members (count)", nm, "", ">= 1");
    auto node_index = [&](const std::string& field, int n) {
        if (n < 0 || n >= nn) detail::refuse(field, n, "", "a node index in [0, " + std::to_string(nn - 1) + "]");
    };
    for (std::size_t i = 0; i < f.nodes.size(); ++i) {
        detail::require_finite(item("frame.nodes", i, f.nodes[i].name) + ".x", f.nodes[i].x, "m");
        detail::require_finite(item("frame.nodes", i, f.nodes[i].name) + ".y", f.nodes[i].y, "m");
    }
    for (std::size_t i = 0; i < f.members.size(); ++i) {
        const Member& m = f.members[i];
        const std::string w = item("frame.members", i, m.name);
        node_index(w + ".start", m.start);
        node_index(w + ".end", m.end);
        if (m.start == m.end) detail::refuse(w + ".end", m.end, "", "a node other than start");
        const double L = f.member_length(static_cast<int>(i));
        if (!(L > 0.0)) detail::refuse(w + " (length)", L, "m", "> 0 (its end nodes coincide)");
        validate(m.section, w + ".section");
        validate(m.material, w + ".material");
        if (m.elements < 1 || m.elements > 1000) detail::refuse(w + ".elements", m.elements, "", "in [1, 1000]");
    }
    std::set<int> supported_rotation;
    for (std::size_t i = 0; i < f.supports.size(); ++i) {
        const std::string w = "frame.supports[" + std::to_string(i) + "]";
        node_index(w + ".node", f.supports[i].node);
        if (f.supports[i].fix_rotation) supported_rotation.insert(f.supports[i].node);
    }
    auto touches = [&](int m, int n) { return f.members[m].start == n || f.members[m].end == n; };
    for (std::size_t i = 0; i < f.joints.size(); ++i) {
        const Joint& j = f.joints[i];
        const std::string w = item("frame.joints", i, j.name);
        node_index(w + ".node", j.node);
        if (j.member_a < 0 || j.member_a >= nm) detail::refuse(w + ".member_a", j.member_a, "", "a member index in [0, " + std::to_string(nm - 1) + "]");
        if (!touches(j.member_a, j.node)) detail::refuse(w + ".member_a", j.member_a, "", "a member that ends at node " + std::to_string(j.node));
        if (j.member_b == ground) {
            if (!supported_rotation.count(j.node))
                detail::refuse(w + ".member_b", j.member_b, "", "a member at the node, or ground (-1) only at a support with fix_rotation");
        } else {
            if (j.member_b < 0 || j.member_b >= nm) detail::refuse(w + ".member_b", j.member_b, "", "a member index or ground (-1)");
            if (j.member_b == j.member_a) detail::refuse(w + ".member_b", j.member_b, "", "a member other than member_a");
            if (!touches(j.member_b, j.node)) detail::refuse(w + ".member_b", j.member_b, "", "a member that ends at node " + std::to_string(j.node));
        }
        if (j.kind == JointKind::Hinge) validate(j.law, w + ".law");
    }
    for (std::size_t i = 0; i < f.loads.size(); ++i) {
        const NodalLoad& l = f.loads[i];
        const std::string w = "frame.loads[" + std::to_string(i) + "]";
        node_index(w + ".node", l.node);
        detail::require_finite(w + ".fx", l.fx, "N");
        detail::require_finite(w + ".fy", l.fy, "N");
        detail::require_finite(w + ".moment", l.moment, "N m");
        if (l.member != -1 && (l.member < 0 || l.member >= nm || !touches(l.member, l.node)))
            detail::refuse(w + ".member", l.member, "", "-1 or a member that ends at the load's node");
        detail::require_non_negative(w + ".history.rise_time", l.history.rise_time, "s");
        if (!(l.history.end > l.history.start)) detail::refuse(w + ".history.end", l.history.end, "s", "> history.start");
    }
    for (std::size_t i = 0; i < f.masses.size(); ++i) {
        const std::string w = "frame.masses[" + std::to_string(i) + "]";
        node_index(w + ".node", f.masses[i].node);
        detail::require_non_negative(w + ".mass", f.masses[i].mass, "kg");
        detail::require_non_negative(w + ".rotary_inertia", f.masses[i].rotary_inertia, "kg m^2");
    }
    for (std::size_t i = 0; i < f.dampers.size(); ++i) {
        const Damper& d = f.dampers[i];
        const std::string w = item("frame.dampers", i, d.name);
        node_index(w + ".node", d.node);
        if (!(std::hypot(d.direction_x, d.direction_y) > 0.0))
            detail::refuse(w + ".direction (length)", std::hypot(d.direction_x, d.direction_y), "", "> 0");
        validate(d.law, w + ".law");
        if (d.count < 1 || d.count > 100) detail::refuse(w + ".count", d.count, "", "in [1, 100]");
    }
    for (std::size_t i = 0; i < f.member_velocities.size(); ++i) {
        const int m = f.member_velocities[i].member;
        if (m < 0 || m >= nm) detail::refuse("frame.member_velocities[" + std::to_string(i) + "].member", m, "", "a member index");
    }
    for (std::size_t i = 0; i < f.node_velocities.size(); ++i)
        node_index("frame.node_velocities[" + std::to_string(i) + "].node", f.node_velocities[i].node);
    detail::require_finite("frame.gravity_x", f.gravity_x, "m/s^2");
    detail::require_finite("frame.gravity_y", f.gravity_y, "m/s^2");
}

}  // namespace crushpad::structures
