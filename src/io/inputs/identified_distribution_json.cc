#include "src/io/inputs/identified_distribution_json.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "src/common/fnv1a.h"
#include "src/common/message_prefix.h"
#include "src/common/number_format.h"
#include "src/common/output_marker.h"
#include "src/io/inputs/model_file_json.h"

namespace adrc {

namespace {

using nlohmann::json;

struct ReadParameter {
  double estimate = 0.0;
  bool identifiable = false;
};

// $.parameters: name → estimate and identifiability.
std::map<std::string, ReadParameter> ReadParameters(JsonObjectReader& root) {
  const JsonNode params = root.Required("parameters", "the estimates, per parameter");
  JsonObjectReader obj = params.Object();
  std::map<std::string, ReadParameter> out;
  for (const auto& item : params.value().items()) {
    JsonObjectReader p = obj.Object(item.key());
    ReadParameter r;
    r.estimate = p.Required("estimate").Number();
    r.identifiable = p.Required("identifiable").Bool();
    out[item.key()] = r;
  }
  return out;
}

// $.covariance: the identified names and the matrix.
void ReadCovariance(JsonObjectReader& root, const std::map<std::string, ReadParameter>& params,
                    IdentifiedPlantDistribution* d) {
  JsonObjectReader cov = root.Object("covariance");
  const JsonNode names = cov.Required("parameters", "the identified parameters' names");
  const std::size_t k = names.ArraySize();
  for (std::size_t i = 0; i < k; ++i) {
    const JsonNode n = names.Element(i);
    const std::string name = n.String();
    const auto it = params.find(name);
    if (it == params.end() || !it->second.identifiable) {
      n.Fail("must be a parameter that $.parameters lists as identifiable");
    }
    d->identified.push_back({name, it->second.estimate});
  }
  for (const auto& [name, p] : params) {
    if (p.identifiable && std::none_of(d->identified.begin(), d->identified.end(),
                                       [&](const auto& q) { return q.name == name; })) {
      names.Fail("must list " + name + " ($.parameters." + name + ".identifiable is true)");
    }
  }
  const JsonNode matrix = cov.Required("matrix", "the covariance, one row per parameter");
  const std::size_t rows = matrix.ArraySize(k, k);
  d->covariance.resize(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(k));
  for (std::size_t a = 0; a < rows; ++a) {
    const JsonNode row = matrix.Element(a);
    row.ArraySize(k, k);
    for (std::size_t b = 0; b < k; ++b) {
      d->covariance(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(b)) =
          row.Element(b).Number();
    }
  }
}

std::ptrdiff_t Position(const std::vector<IdentifiedPlantDistribution::Parameter>& list,
                        const std::string& name) {
  for (std::size_t i = 0; i < list.size(); ++i) {
    if (list[i].name == name) return static_cast<std::ptrdiff_t>(i);
  }
  return -1;
}

// $.identifiability.combinations[i].terms into d->coupling.
void ReadCombinations(JsonObjectReader& root, IdentifiedPlantDistribution* d) {
  d->coupling = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(d->identified.size()),
                                      static_cast<Eigen::Index>(d->fallback.size()));
  JsonObjectReader ia = root.Object("identifiability");
  const std::optional<JsonNode> combos = ia.Get("combinations");
  if (!combos) return;
  for (std::size_t i = 0; i < combos->ArraySize(); ++i) {
    JsonObjectReader c = combos->Element(i).Object();
    const JsonNode terms = c.Required("terms", "coefficient per parameter");
    JsonObjectReader t = terms.Object();
    std::ptrdiff_t base = -1;
    double base_coef = 0.0;
    std::vector<std::pair<std::ptrdiff_t, double>> dep;
    for (const auto& item : terms.value().items()) {
      const JsonNode n = t.Required(item.key());
      const double coef = n.Number();
      if (const std::ptrdiff_t b = Position(d->identified, item.key()); b >= 0) {
        if (base >= 0) n.Fail("a combination has one identified parameter (the base); two here");
        base = b;
        base_coef = coef;
      } else if (const std::ptrdiff_t j = Position(d->fallback, item.key()); j >= 0) {
        dep.emplace_back(j, coef);
      } else {
        n.Fail("must be a parameter of $.parameters");
      }
    }
    if (base < 0 || base_coef == 0.0) {
      terms.Fail("must hold one identified parameter with a coefficient != 0");
    }
    for (const auto& [j, coef] : dep) d->coupling(base, j) = coef / base_coef;
  }
}

}  // namespace

IdentifiedPlantDistribution IdentifiedDistributionFromJson(const JsonNode& node,
                                                           const std::string& text_hash) {
  JsonObjectReader root = node.Object();
  const JsonNode schema = root.Required("schema", kIdentificationSchema);
  if (!schema.value().is_string() || schema.String() != kIdentificationSchema) {
    schema.Fail(std::string("must be \"") + kIdentificationSchema +
                "\" (an identified.json written by adrc identify)");
  }
  IdentifiedPlantDistribution d;
  if (text_hash.empty()) {
    d.source = root.Required("source").String();
    d.source_fnv1a64 = root.Required("source_fnv1a64").String();
    root.Read("fallback_percent", &d.fallback_percent, NumberRange::Closed(0, kMaxFallbackPercent));
  } else {
    d.source = node.source();
    d.source_fnv1a64 = text_hash;
  }
  const std::map<std::string, ReadParameter> params = ReadParameters(root);
  for (const auto& [name, p] : params) {
    if (!p.identifiable) d.fallback.push_back({name, p.estimate});
  }
  std::stable_sort(d.fallback.begin(), d.fallback.end(), [](const auto& a, const auto& b) {
    return ParameterIndex(a.name) < ParameterIndex(b.name);
  });
  ReadCovariance(root, params, &d);
  ReadCombinations(root, &d);
  if (const std::string err = ValidateIdentifiedDistribution(d); !err.empty()) {
    throw InputError(MessagePrefix(node.source()) + node.path() + "." + err);
  }
  return d;
}

IdentifiedPlantDistribution LoadIdentifiedDistribution(const std::string& path) {
  RequireCompleteOutput(path, "identified.json");
  const std::string text = ReadTextFile(path, "identified.json");
  const json j = ParseJsonStrict(text, path);
  return IdentifiedDistributionFromJson(JsonNode(j, "$", path), Fnv1a64Hex(text));
}

json IdentifiedDistributionToJson(const IdentifiedPlantDistribution& d) {
  json params = json::object(), names = json::array(), matrix = json::array();
  for (const auto& p : d.identified) {
    params[p.name] = {{"estimate", p.estimate}, {"identifiable", true}};
    names.push_back(p.name);
  }
  for (const auto& p : d.fallback) {
    params[p.name] = {{"estimate", p.estimate}, {"identifiable", false}};
  }
  for (Eigen::Index a = 0; a < d.covariance.rows(); ++a) {
    json row = json::array();
    for (Eigen::Index b = 0; b < d.covariance.cols(); ++b) row.push_back(d.covariance(a, b));
    matrix.push_back(row);
  }
  json combos = json::array();
  for (std::size_t b = 0; b < d.identified.size(); ++b) {
    json terms = {{d.identified[b].name, 1.0}};
    for (std::size_t j = 0; j < d.fallback.size(); ++j) {
      const double a = d.coupling(static_cast<Eigen::Index>(b), static_cast<Eigen::Index>(j));
      if (a != 0.0) terms[d.fallback[j].name] = a;
    }
    if (terms.size() > 1) combos.push_back({{"terms", terms}});
  }
  return {{"schema", kIdentificationSchema},
          {"source", d.source},
          {"source_fnv1a64", d.source_fnv1a64},
          {"fallback_percent", d.fallback_percent},
          {"parameters", params},
          {"covariance", {{"parameters", names}, {"matrix", matrix}}},
          {"identifiability", {{"combinations", combos}}}};
}

std::string IdentifiedDistributionText(const IdentifiedPlantDistribution& d) {
  std::string out = d.source + " (FNV-1a " + d.source_fnv1a64 +
                    "): " + std::to_string(d.identified.size()) +
                    " identified parameters (multivariate normal: ";
  for (std::size_t i = 0; i < d.identified.size(); ++i) {
    out += (i ? ", " : "") + d.identified[i].name;
  }
  out += "), " + std::to_string(d.fallback.size()) + " not identifiable";
  if (d.fallback.empty()) return out;
  out += " (uniform ±" + FormatNumber(d.fallback_percent) + " % around the file's value: ";
  for (std::size_t i = 0; i < d.fallback.size(); ++i) out += (i ? ", " : "") + d.fallback[i].name;
  return out + ")";
}

}  // namespace adrc
