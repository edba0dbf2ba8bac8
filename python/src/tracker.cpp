// mrtt.Tracker: the tracker of unlabelled detections (DESIGN.md §9) fed scan by scan, its
// tracks as numpy arrays.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <numbers>

#include "bindings.hpp"
#include "conversions.hpp"
#include "mrtt/error.hpp"
#include "mrtt/format/scan_json.hpp"

namespace mrtt::python {

namespace {

/// The live tracks, laid out as arrays once per read of Tracker.tracks.
struct TrackArrays {
  py::array_t<std::int64_t> ids, hits, misses;
  py::object status;  // numpy array of str
  py::array_t<double> means, covariances, birth_times;
};

TrackArrays to_arrays(const std::vector<Track>& tracks) {
  const auto n = static_cast<py::ssize_t>(tracks.size());
  TrackArrays a;  // one array at a time into a complete object, as simulate.cpp explains
  a.ids = py::array_t<std::int64_t>(n);
  a.hits = py::array_t<std::int64_t>(n);
  a.misses = py::array_t<std::int64_t>(n);
  a.means = py::array_t<double>({n, py::ssize_t{2}});
  a.covariances = py::array_t<double>({n, py::ssize_t{2}, py::ssize_t{2}});
  a.birth_times = py::array_t<double>(n);
  auto ids = a.ids.mutable_unchecked<1>();
  auto hits = a.hits.mutable_unchecked<1>();
  auto misses = a.misses.mutable_unchecked<1>();
  auto means = a.means.mutable_unchecked<2>();
  auto covariances = a.covariances.mutable_unchecked<3>();
  auto birth_times = a.birth_times.mutable_unchecked<1>();
  py::list status;
  for (py::ssize_t k = 0; k < n; ++k) {
    const Track& t = tracks[static_cast<std::size_t>(k)];
    ids(k) = t.id;
    hits(k) = t.hits;
    misses(k) = t.misses;
    birth_times(k) = t.birth_time;
    for (py::ssize_t r = 0; r < 2; ++r) {
      means(k, r) = t.estimate.mean(r);
      for (py::ssize_t c = 0; c < 2; ++c) covariances(k, r, c) = t.estimate.covariance(r, c);
    }
    status.append(std::string(to_string(t.status)));
  }
  a.status = py::module_::import("numpy").attr("array")(status, py::arg("dtype") = "U9");
  return a;
}

/// The settings: a dict or a path of a tracker file (docs/formats.md), or none; keyword fields
/// added to (or replacing those of) the dict; association= last, as `mrtt track --association`.
TrackerSetup to_setup(py::handle settings, const std::optional<std::string>& association, const py::kwargs& fields) {
  TrackerSetup setup;
  if (const auto path = as_path(settings)) {
    if (!fields.empty())
      throw py::type_error("Tracker: keyword fields need settings as a dict (or none), not a file: put them in the file");
    setup = read_tracker_file(*path);
  } else if (settings.is_none() || py::isinstance<py::dict>(settings)) {
    py::dict merged = settings.is_none() ? py::dict() : settings.attr("copy")().cast<py::dict>();  // the caller's stays as it is
    for (const auto [key, value] : fields) merged[key] = value;
    setup = parse_tracker_json(dump_json(merged), "");
  } else {
    throw py::type_error("Tracker: settings must be a dict, a path of a tracker file, or None");
  }
  if (association) {
    const auto chosen = parse_association(*association);
    if (!chosen) throw InvalidInput("association", "unknown association \"" + *association + "\" (expected gnn or jpda)");
    setup.settings.association = *chosen;
  }
  return setup;
}

/// One scan's dict (a scans.jsonl line's fields), read by the file's reader at `where`.
Scan to_scan(double stamp, const py::dict& fields, const std::string& where) {
  py::dict line = fields.attr("copy")().cast<py::dict>();
  line["stamp"] = stamp;
  return parse_scan_json(dump_json(line), where).scan;
}

py::dict to_report(const TrackerStepReport& report) {
  std::vector<int> deleted;
  for (const Track& t : report.deleted) deleted.push_back(t.id);
  py::dict d;
  d["born"] = report.born;
  d["deleted"] = deleted;
  d["detections"] = report.detections;
  d["gnn_clusters"] = report.gnn_clusters;
  return d;
}

}  // namespace

void bind_tracker(py::module_& m) {
  using namespace pybind11::literals;
  py::class_<TrackArrays>(m, "Tracks", "The live tracks (tentative and confirmed) in order of id, as numpy arrays.")
      .def_readonly("ids", &TrackArrays::ids, "(n,) int64: ids, never reused within one tracker.")
      .def_readonly("status", &TrackArrays::status, "(n,) str: \"tentative\" or \"confirmed\".")
      .def_readonly("means", &TrackArrays::means, "(n, 2): the estimates' means, m.")
      .def_readonly("covariances", &TrackArrays::covariances, "(n, 2, 2): the estimates' covariances, m².")
      .def_readonly("hits", &TrackArrays::hits, "(n,) int64: steps with a detection, the birth step included.")
      .def_readonly("misses", &TrackArrays::misses, "(n,) int64: consecutive expected but missed steps.")
      .def_readonly("birth_times", &TrackArrays::birth_times, "(n,): the stamp each track was started at.")
      .def("__len__", [](const TrackArrays& a) { return a.ids.size(); });

  py::class_<Tracker>(m, "Tracker", R"doc(
The tracker of unlabelled detections (DESIGN.md §9, docs/tracking.md): gating, GNN or JPDA
association, track initiation, M-of-N confirmation and deletion; what ``mrtt track`` runs.

``settings`` is a dict of the tracker file's fields (docs/formats.md: detection_probability,
clutter_rate, sensor_noise, birth_model, confirm, miss_limit, max_trace, targets, ...), the path
of such a file, or None (every default); keyword arguments add fields to the dict, e.g.
``Tracker(association="jpda", detection_probability=0.9, clutter_rate=2)``. ``association``
("gnn" or "jpda") overrides the settings'. A bad field raises ValueError naming it.
)doc")
      .def(py::init([](py::handle settings, std::optional<std::string> association, const py::kwargs& fields) {
             const TrackerSetup setup = to_setup(settings, association, fields);
             return Tracker(setup.settings, setup.known, setup.start_time);
           }),
           "settings"_a = py::none(), py::kw_only(), "association"_a = py::none())
      .def(
          "update",
          [](Tracker& tracker, double stamp, py::handle pose, const std::string& sensor, py::handle detections, int robot,
             double max_range, double fov) {
            py::dict scan, region;
            region["kind"] = sensor;
            region["max_range"] = max_range;
            region["fov"] = fov;
            scan["robot"] = robot;
            scan["pose"] = pose;
            scan["sensor"] = region;
            scan["detections"] = detections;
            const Scan read = to_scan(stamp, scan, "");
            return to_report(tracker.step(stamp, {read}));
          },
          "stamp"_a, "pose"_a, "sensor"_a, "detections"_a, py::kw_only(), "robot"_a = 0,
          "max_range"_a = std::numeric_limits<double>::infinity(), "fov"_a = 2 * std::numbers::pi, R"doc(
One tracker step at ``stamp`` with one robot's scan: ``pose`` [x, y, theta], ``sensor`` "range",
"bearing" or "range_bearing" seeing ``max_range`` and ``fov``, ``detections`` an (n, 1) or (n, 2)
array of its measurements ([range], [bearing] or [range, bearing]; n may be 0). Several robots'
scans of one stamp are one step: give them together to :meth:`step`. Returns the step's report:
{"born": ids, "deleted": ids, "detections": n, "gnn_clusters": JPDA clusters associated by GNN}.
)doc")
      .def(
          "step",
          [](Tracker& tracker, double stamp, const py::list& scans) {
            std::vector<Scan> read;
            for (std::size_t i = 0; i < scans.size(); ++i) {
              if (!py::isinstance<py::dict>(scans[i])) throw py::type_error("scans[" + std::to_string(i) + "]: expected a dict");
              read.push_back(to_scan(stamp, scans[i].cast<py::dict>(), "scans[" + std::to_string(i) + "]"));
            }
            return to_report(tracker.step(stamp, read));
          },
          "stamp"_a, "scans"_a, R"doc(
One tracker step at ``stamp`` with every robot's scan of it: ``scans`` a list of dicts with a
scans.jsonl line's fields but the stamp ({"robot", "pose", "sensor": {"kind", "max_range",
"fov"}, "detections"}). Returns the step's report, as :meth:`update`.
)doc")
      .def_property_readonly("tracks", [](const Tracker& t) { return to_arrays(t.tracks()); },
                             "The live tracks, as an mrtt.Tracks of numpy arrays.")
      .def_property_readonly("time", &Tracker::time, "The stamp of the last step (the start time before the first).")
      .def_property_readonly("association", [](const Tracker& t) { return std::string(to_string(t.settings().association)); })
      .def("__repr__", [](const Tracker& t) {
        return "mrtt.Tracker(" + std::string(to_string(t.settings().association)) + ", " + std::to_string(t.tracks().size()) +
               " tracks at t = " + std::to_string(t.time()) + ")";
      });
}

}  // namespace mrtt::python
