#include "f15/io/json_schema.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <valijson/adapters/nlohmann_json_adapter.hpp>
#include <valijson/schema.hpp>
#include <valijson/schema_parser.hpp>
#include <valijson/validation_results.hpp>
#include <valijson/validator.hpp>
#include <vector>

namespace f15::io {

using nlohmann::json;

struct JsonSchema::Impl {
    json doc;
    valijson::Schema schema;
    std::string id;
};

namespace {

// One step of a field's path: an object key or an array index.
struct Step {
    std::string key;
    bool index = false;
};

std::string field_text(const std::vector<Step>& path) {
    std::string s;
    for (const auto& p : path) s += p.index ? "[" + p.key + "]" : (s.empty() ? "" : ".") + p.key;
    return s.empty() ? "(top level)" : s;
}

std::string pointer_text(const std::vector<Step>& path) {
    if (path.empty()) return "the top level";
    std::string s;
    for (const auto& p : path) {
        s += "/";
        for (char c : p.key) s += c == '~' ? std::string("~0") : c == '/' ? std::string("~1") : std::string(1, c);
    }
    return s;
}

std::string number_text(double x) {
    std::ostringstream os;
    os << x;
    return os.str();
}

// Strings without quotes (as the loaders list allowed names), anything else as JSON.
std::string value_text(const json& v) { return v.is_string() ? v.get<std::string>() : v.dump(); }

// The schemas that apply at one place of the instance (the sub-schema itself, what its $ref
// points to, its allOf entries and the if/then/else branch the instance takes).
class Resolver {
public:
    explicit Resolver(const json& root) : root_(root) {}

    void expand(const json& s, const json* inst, std::vector<const json*>& out, int depth = 0) const {
        if (depth > 32 || !s.is_object()) return;
        const json* r = &s;
        for (int i = 0; i < 32 && r->contains("$ref") && (*r)["$ref"].is_string(); ++i) {
            const std::string ref = (*r)["$ref"];
            if (ref.empty() || ref[0] != '#') return;
            const json::json_pointer p(ref.substr(1));
            if (!root_.contains(p)) return;
            r = &root_.at(p);
        }
        out.push_back(r);
        if (r->contains("allOf") && (*r)["allOf"].is_array())
            for (const auto& e : (*r)["allOf"]) expand(e, inst, out, depth + 1);
        if (r->contains("if")) {
            const bool taken = inst && holds((*r)["if"], *inst);
            const char* branch = taken ? "then" : "else";
            if (r->contains(branch)) expand((*r)[branch], inst, out, depth + 1);
        }
    }

    // The schemas of a child (key or index) given the parent's.
    std::vector<const json*> child(const std::vector<const json*>& parent, const Step& step, const json* child_inst) const {
        std::vector<const json*> out;
        for (const json* s : parent) {
            if (step.index) {
                if (s->contains("items") && (*s)["items"].is_object()) expand((*s)["items"], child_inst, out);
                // A tuple ("items": [schema per index]), as the physical ranges of PAR(1..8).
                const std::size_t k = std::strtoul(step.key.c_str(), nullptr, 10);
                if (s->contains("items") && (*s)["items"].is_array() && k < (*s)["items"].size()) expand((*s)["items"][k], child_inst, out);
            } else if (s->contains("properties") && (*s)["properties"].contains(step.key)) {
                expand((*s)["properties"][step.key], child_inst, out);
            } else if (s->contains("additionalProperties") && (*s)["additionalProperties"].is_object()) {
                expand((*s)["additionalProperties"], child_inst, out);
            }
        }
        return out;
    }

private:
    // The conditions the suite's schemas use in "if": "required", and "properties" with "const".
    static bool holds(const json& cond, const json& inst) {
        if (!inst.is_object()) return false;
        if (cond.contains("required"))
            for (const auto& k : cond["required"])
                if (!k.is_string() || !inst.contains(k.get<std::string>())) return false;
        if (cond.contains("properties"))
            for (const auto& [k, sub] : cond["properties"].items())
                if (inst.contains(k) && sub.contains("const") && inst[k] != sub["const"]) return false;
        return true;
    }

    const json& root_;
};

const json* keyword(const std::vector<const json*>& schemas, const char* k) {
    for (const json* s : schemas)
        if (s->contains(k)) return &(*s)[k];
    return nullptr;
}

double bound(const std::vector<const json*>& schemas, const char* k, double fallback) {
    const json* b = keyword(schemas, k);
    return b && b->is_number() ? b->get<double>() : fallback;
}

std::string type_phrase(const std::string& t, bool plural) {
    if (t == "number") return plural ? "numbers" : "a number";
    if (t == "integer") return plural ? "integers" : "an integer";
    if (t == "string") return plural ? "strings" : "a string";
    if (t == "boolean") return plural ? "booleans" : "true or false";
    if (t == "object") return plural ? "objects" : "a JSON object";
    if (t == "array") return plural ? "arrays" : "an array";
    if (t == "null") return "null";
    return t;
}

// What a field may be, in words.
std::string describe(const Resolver& resolver, const std::vector<const json*>& schemas) {
    if (const json* t = keyword(schemas, "title"); t && t->is_string()) return t->get<std::string>();
    if (const json* c = keyword(schemas, "const")) return c->dump();
    if (const json* e = keyword(schemas, "enum"); e && e->is_array()) {
        std::string s;
        for (const auto& v : *e) s += (s.empty() ? "" : ", ") + value_text(v);
        return "one of " + s;
    }
    const json* type = keyword(schemas, "type");
    if (!type) return "as the schema says";
    if (type->is_array()) {
        std::string s;
        for (const auto& t : *type) s += (s.empty() ? "" : " or ") + type_phrase(t.get<std::string>(), false);
        return s;
    }
    const std::string t = type->get<std::string>();
    if (t == "number" || t == "integer") {
        const double lo = bound(schemas, "minimum", -INFINITY), hi = bound(schemas, "maximum", INFINITY);
        if (std::isinf(lo) && std::isinf(hi)) return type_phrase(t, false);
        return type_phrase(t, false) + " in [" + number_text(lo) + ", " + number_text(hi) + "]";
    }
    if (t == "array") {
        std::vector<const json*> items = resolver.child(schemas, Step{"0", true}, nullptr);
        const json* it = keyword(items, "type");
        const std::string what = it && it->is_string() ? type_phrase(it->get<std::string>(), true) : "values";
        const json* lo = keyword(schemas, "minItems");
        const json* hi = keyword(schemas, "maxItems");
        if (lo && hi && *lo == *hi) return "an array of " + lo->dump() + " " + what;
        return "an array of " + what;
    }
    return type_phrase(t, false);
}

// The property names the schemas allow (in the schemas' order, without repeats).
std::string allowed_properties(const std::vector<const json*>& schemas) {
    std::vector<std::string> names;
    for (const json* s : schemas)
        if (s->contains("properties"))
            for (const auto& [k, v] : (*s)["properties"].items())
                if (std::find(names.begin(), names.end(), k) == names.end()) names.push_back(k);
    std::string out;
    for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
    return out;
}

// The text after `start` up to the last quote (valijson's "... property 'NAME'.").
std::string quoted_name(const std::string& d, const std::string& start) {
    const auto a = d.find(start);
    if (a == std::string::npos) return {};
    const auto b = d.rfind('\'');
    const auto from = a + start.size();
    return b > from ? d.substr(from, b - from) : std::string{};
}

enum class Kind { summary, missing, unknown, type, range, constant, enumeration, count, pattern, other };

struct Violation {
    std::vector<Step> path;  // of the field
    Kind kind = Kind::other;
    std::string description;
    std::size_t order = 0;
};

Kind classify(const std::string& d) {
    auto starts = [&](const char* p) { return d.rfind(p, 0) == 0; };
    if (starts("Missing required property")) return Kind::missing;
    if (starts("Object contains a property that could not be validated")) return Kind::unknown;
    if (starts("Value type not permitted")) return Kind::type;
    if (starts("Expected number")) return Kind::range;
    if (starts("Failed to match expected value set by 'const'")) return Kind::constant;
    if (starts("Failed to match against any enum values")) return Kind::enumeration;
    if (starts("Array should contain") || starts("Object should have") || starts("String should be")) return Kind::count;
    if (starts("Failed to match regex")) return Kind::pattern;
    if (starts("Failed to validate") || starts("Cannot validate")) return Kind::summary;
    return Kind::other;
}

}  // namespace

JsonSchema::JsonSchema(std::string_view text) : impl_(std::make_unique<Impl>()) {
    try {
        impl_->doc = json::parse(text);
        impl_->id = impl_->doc.value("$id", "(schema without $id)");
        valijson::SchemaParser parser(valijson::SchemaParser::kDraft7);
        valijson::adapters::NlohmannJsonAdapter adapter(impl_->doc);
        parser.populateSchema(adapter, impl_->schema);
    } catch (const std::exception& e) {
        throw std::logic_error(std::string("a JSON Schema of the suite cannot be read: ") + e.what());
    }
}

JsonSchema::~JsonSchema() = default;

const std::string& JsonSchema::id() const { return impl_->id; }

std::string JsonSchema::violation(const json& doc) const {
    valijson::Validator validator;
    valijson::ValidationResults results;
    valijson::adapters::NlohmannJsonAdapter target(doc);
    try {
        if (validator.validate(impl_->schema, target, &results)) return {};
    } catch (const std::exception& e) {  // not expected; a clean rejection all the same
        return "(top level): cannot be checked against the schema " + impl_->id + ": " + e.what();
    }

    // valijson's context is "<root>", then "[key]" or "[index]" per level: walk the document to
    // tell keys from indices.
    std::vector<Violation> found;
    for (const auto& e : results) {
        Violation v;
        v.description = e.description;
        v.kind = classify(e.description);
        v.order = found.size();
        const json* node = &doc;
        for (std::size_t i = 1; i < e.context.size(); ++i) {
            std::string c = e.context[i];
            if (c.size() >= 2 && c.front() == '[' && c.back() == ']') c = c.substr(1, c.size() - 2);
            const bool index = node && node->is_array();
            v.path.push_back({c, index});
            if (node && index) {
                const std::size_t k = std::strtoul(c.c_str(), nullptr, 10);
                node = k < node->size() ? &(*node)[k] : nullptr;
            } else if (node && node->is_object() && node->contains(c)) {
                node = &(*node)[c];
            } else {
                node = nullptr;
            }
        }
        if (v.kind == Kind::missing) v.path.push_back({quoted_name(e.description, "property '"), false});
        if (v.kind == Kind::unknown) v.path.push_back({quoted_name(e.description, "constraints: '"), false});
        found.push_back(std::move(v));
    }
    if (found.empty()) return "(top level): does not satisfy the schema " + impl_->id;
    // The most specific: not a summary, deepest, present before missing, first found.
    const auto best = std::min_element(found.begin(), found.end(), [](const Violation& a, const Violation& b) {
        const bool sa = a.kind == Kind::summary, sb = b.kind == Kind::summary;
        if (sa != sb) return sb;
        if (a.path.size() != b.path.size()) return a.path.size() > b.path.size();
        const bool ma = a.kind == Kind::missing, mb = b.kind == Kind::missing;
        if (ma != mb) return mb;
        return a.order < b.order;
    });
    const Violation& v = *best;

    // The schemas and the value at the field, and at its parent.
    const Resolver resolver(impl_->doc);
    std::vector<const json*> schemas, parent;
    resolver.expand(impl_->doc, &doc, schemas);
    const json* node = &doc;
    for (const auto& step : v.path) {
        const json* next = nullptr;
        if (node && step.index && node->is_array()) {
            const std::size_t k = std::strtoul(step.key.c_str(), nullptr, 10);
            if (k < node->size()) next = &(*node)[k];
        } else if (node && !step.index && node->is_object() && node->contains(step.key)) {
            next = &(*node)[step.key];
        }
        parent = schemas;
        schemas = resolver.child(schemas, step, next);
        node = next;
    }

    std::string what;
    switch (v.kind) {
        case Kind::missing: what = "missing"; break;
        case Kind::unknown: what = "unknown field (allowed: " + allowed_properties(parent) + ")"; break;
        case Kind::range:
            what = (node && node->is_number() ? number_text(node->get<double>()) : std::string("the value")) +
                   " is outside the allowed range [" + number_text(bound(schemas, "minimum", -INFINITY)) + ", " +
                   number_text(bound(schemas, "maximum", INFINITY)) + "]";
            // A leaf's "description" says what the bounds are (the physical ranges: where they
            // come from and how to go beyond them).
            if (const json* d = keyword(schemas, "description"); d && d->is_string()) what += " (" + d->get<std::string>() + ")";
            break;
        case Kind::enumeration: {
            std::string allowed;
            if (const json* e = keyword(schemas, "enum"); e && e->is_array())
                for (const auto& x : *e) allowed += (allowed.empty() ? "" : ", ") + value_text(x);
            what = (node ? node->dump() : std::string("the value")) + " is not allowed (allowed: " + allowed + ")";
            break;
        }
        case Kind::type:
        case Kind::pattern:
        case Kind::constant:
        case Kind::count: what = "must be " + describe(resolver, schemas); break;
        default: what = v.description; break;
    }
    return field_text(v.path) + ": " + what + " (schema " + impl_->id + " at " + pointer_text(v.path) + ")";
}

}  // namespace f15::io
