// The report's latency views: speed-up per instance against a baseline,
// quality against a reference, anytime curves (docs/bench.md, "Views").
#include <sstream>

#include "views_data.hpp"

namespace exsched::runner::views_detail {

// ---- speed-up (latency per instance) ----

std::vector<Table> speedup_tables(const Family& F, const ViewOptions& o) {
  Table lat;
  lat.title = F.name + ": latency per instance";
  lat.head = {"backend", "instances", "optimal", "checker-valid", "median latency ms", "mean latency ms",
              "max latency ms"};
  for (const auto& l : F.labels) {
    std::vector<double> t;
    std::size_t n = 0, opt = 0, valid = 0;
    for (const auto& i : F.instances)
      if (const auto* c = F.cell(i, l)) {
        ++n;
        opt += c->front().status == "optimal";
        valid += c->front().valid;
        t.push_back(latency(*c, o.latency));
      }
    const std::string N = std::to_string(n);
    lat.rows.push_back({l, N, std::to_string(opt) + "/" + N, std::to_string(valid) + "/" + N,
                        ms(median(t)), ms(mean(t)), ms(max_of(t))});
  }
  lat.notes.push_back("Per instance, the latency of a backend is the " + o.latency +
                      " of its runs' solve times (repeats and seeds); the columns are the median, mean and maximum "
                      "of those over the instances. optimal and checker-valid: of the first run (seed, repeat 1).");

  std::vector<Table> out{lat};
  if (!o.baseline.empty()) {
    Table sp;
    sp.title = F.name + ": speed-up over " + o.baseline;
    sp.head = {"backend", "over", "instances", "median speed-up", "minimum speed-up", "maximum speed-up"};
    for (const auto& l : F.labels) {
      if (l == o.baseline) continue;
      std::vector<double> ratio;
      for (const auto& i : F.instances) {
        const auto *a = F.cell(i, l), *b = F.cell(i, o.baseline);
        if (a && b) ratio.push_back(latency(*b, o.latency) / std::max(latency(*a, o.latency), 1e-9));
      }
      sp.rows.push_back({l, o.baseline, std::to_string(ratio.size()),
                         ratio.empty() ? "-" : fmt("%.2fx", median(ratio)),
                         ratio.empty() ? "-" : fmt("%.2fx", min_of(ratio)),
                         ratio.empty() ? "-" : fmt("%.2fx", max_of(ratio))});
    }
    sp.notes.push_back("Speed-up on an instance = " + o.baseline + "'s latency / the backend's latency (> 1: faster "
                       "than " + o.baseline + ").");
    out.push_back(sp);
  }
  // Agreement of the first runs, against the first label.
  if (F.labels.size() > 1) {
    const std::string& first = F.labels.front();
    std::size_t all_opt = 0, mismatch = 0;
    std::map<std::string, std::pair<std::size_t, std::size_t>> bw;  // label -> (better, worse) than first
    for (const auto& i : F.instances) {
      bool every = true;
      for (const auto& l : F.labels) every = every && F.cell(i, l) && F.cell(i, l)->front().status == "optimal";
      const auto* f = F.cell(i, first);
      if (!f) continue;
      if (every) ++all_opt;
      for (const auto& l : F.labels) {
        const auto* c = F.cell(i, l);
        if (!c || l == first) continue;
        const double v = c->front().value, v0 = f->front().value;
        if (every && std::fabs(v - v0) > 1e-6) ++mismatch;
        if (!every && better(v, v0, F.maximize)) ++bw[l].first;
        if (!every && better(v0, v, F.maximize)) ++bw[l].second;
      }
    }
    out.front().notes.push_back("Instances that every backend solved to proven optimality: " + std::to_string(all_opt) +
                                ", with different values: " + std::to_string(mismatch) + ".");
    for (const auto& l : F.labels)
      if (l != first)
        out.front().notes.push_back("On the instances where some backend did not prove optimality, " + l +
                                    " returned a better schedule than " + first + " on " +
                                    std::to_string(bw[l].first) + " and a worse one on " +
                                    std::to_string(bw[l].second) + ".");
  }
  return out;
}

// ---- quality against a reference ----

namespace {

// Reference of an instance: the known value, or the best first run of any
// label when that is better.
std::map<std::string, double> references(const Family& F) {
  std::map<std::string, double> ref;
  for (const auto& i : F.instances) {
    std::optional<double> best;
    const Known& k = F.known.at(i);
    if (k.present) best = k.value;
    for (const auto& l : F.labels)
      if (const auto* c = F.cell(i, l); c && c->front().valid)
        if (!best || better(c->front().value, *best, F.maximize)) best = c->front().value;
    if (best) ref[i] = *best;
  }
  return ref;
}

}  // namespace

Table gaps_table(const Family& F, const ViewOptions& o) {
  const auto ref = references(F);
  Table t;
  t.title = F.name + ": value against the reference";
  t.head = {"backend", "instances", "checker-valid", "mean value", "% of reference", "at reference",
            o.baseline.empty() ? std::string("closes % of the first backend's shortfall")
                               : "closes % of " + o.baseline + "'s shortfall",
            "median latency ms", "mean latency ms", "max latency ms"};
  const std::string base = o.baseline.empty() ? F.labels.front() : o.baseline;
  std::size_t proven = 0, known = 0;
  for (const auto& i : F.instances) {
    known += F.known.at(i).present;
    proven += F.known.at(i).present && F.known.at(i).proven;
  }
  for (const auto& l : F.labels) {
    double n = 0, valid = 0, sum = 0, rsum = 0, at = 0, shortfall = 0, gain = 0;
    bool have_base = true;
    std::vector<double> lat;
    for (const auto& i : F.instances) {
      const auto* c = F.cell(i, l);
      if (!c || !ref.count(i)) continue;
      const Run& r = c->front();
      n += 1;
      valid += r.valid;
      sum += r.value;
      rsum += ref.at(i);
      at += r.valid && at_least(r.value, ref.at(i), F.maximize);
      lat.push_back(latency(*c, o.latency));
      if (const auto* b = F.cell(i, base)) {
        shortfall += std::fabs(ref.at(i) - b->front().value);
        gain += (F.maximize ? 1 : -1) * (r.value - b->front().value);
      } else {
        have_base = false;
      }
    }
    if (n == 0) continue;
    t.rows.push_back({l, num(n), fmt("%.1f%%", 100 * valid / n), fmt("%.3f", sum / n),
                      rsum != 0 ? fmt("%.2f", 100 * sum / rsum) : "-", num(at),
                      have_base && shortfall > 0 ? fmt("%.1f", 100 * gain / shortfall) : "-",
                      ms(median(lat)), ms(mean(lat)), ms(max_of(lat))});
  }
  t.notes.push_back("Reference of an instance: its known value (" + std::to_string(known) + " of " +
                    std::to_string(F.instances.size()) + " instances have one, " + std::to_string(proven) +
                    " proven optimal), or the best first run of any backend when that is better. value = the first "
                    "run's (seed, repeat 1) first objective, 0 without a valid schedule; latency per instance = the " +
                    o.latency + " over the runs (repeats), then the median, mean and maximum over the instances.");
  return t;
}

// ---- anytime ----

Table anytime_table(const Family& F) {
  std::map<std::string, double> ref;  // known, or the best final value of any run
  for (const auto& i : F.instances) {
    std::optional<double> best;
    if (F.known.at(i).present) best = F.known.at(i).value;
    for (const auto& l : F.labels)
      if (const auto* c = F.cell(i, l))
        for (const auto& r : *c)
          if (r.valid && (!best || better(r.value, *best, F.maximize))) best = r.value;
    if (best && *best != 0) ref[i] = *best;
  }
  double horizon = 0;
  for (const auto& [k, runs] : F.cells)
    for (const auto& r : runs) horizon = std::max(horizon, r.time);
  std::vector<double> ts;
  for (double t = 1e-4; t < 10 * horizon && t <= 1e4; t *= 10) ts.push_back(t);
  if (ts.empty()) ts.push_back(1e-4);
  Table t;
  t.title = F.name + ": anytime (mean value / reference at time t)";
  t.head = {"backend", "runs"};
  for (double x : ts) t.head.push_back("t=" + num(x) + " s");
  for (const auto& l : F.labels) {
    std::vector<double> sum(ts.size(), 0.0);
    std::size_t n = 0;
    for (const auto& i : F.instances) {
      const auto* c = F.cell(i, l);
      if (!c || !ref.count(i)) continue;
      for (const auto& r : *c) {
        ++n;
        if (!r.valid) continue;  // counts 0 throughout
        for (std::size_t k = 0; k < ts.size(); ++k) {
          std::optional<double> v;
          if (r.trajectory.empty()) {
            if (r.time <= ts[k]) v = r.value;
          } else {
            for (const auto& [at, val] : r.trajectory)
              if (at <= ts[k] && (!v || better(val, *v, F.maximize))) v = val;
          }
          if (v) sum[k] += *v / ref.at(i);
        }
      }
    }
    std::vector<std::string> row{l, std::to_string(n)};
    for (double s : sum) row.push_back(n ? fmt("%.3f", s / static_cast<double>(n)) : "-");
    t.rows.push_back(std::move(row));
  }
  t.notes.push_back("At time t, a run counts the best value on its trajectory (the backend's anytime curve) reached "
                    "by t (0 before its first schedule; a run without a trajectory counts its final value from its "
                    "solve time on), divided by the instance's reference: the known value, or the best final value "
                    "of any run when that is better. Mean over runs.");
  return t;
}


}  // namespace exsched::runner::views_detail
