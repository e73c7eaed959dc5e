"""Impact records -> one CSV table, a row per record."""


from diskimpact import models

from .base import RecordAnalysis

SHARED = ("model", "curve", "label", "impact_velocity", "temperature", "seed", "dt", "wall_decay")
MEASURES = ("cor", "contact_time", "max_compression", "max_force", "energy_drift", "energy_drift_max",
            "steps", "wall_seconds")
TAG_PREFIX = "tag_"


class RecordTable(RecordAnalysis):
    """results["rows"]: one dict per record, sorted by model, curve, T, v, seed.

    Columns: the shared scene fields, the curve and legend label the model gives, every knob,
    the shared measures, disk_radius (R in the model's length unit), temperature_points (the
    mass points T0 refers to), plastic (1/0, empty for a model that cannot deform plastically),
    every model's own results, and the tags as tag_<key>.
    results["columns"]: their union in that order (a knob or result a row lacks is empty).
    """

    def _prepare(self):
        self.results["rows"] = []

    def _single_record(self, record, path):
        spec = models.get(record.model)
        row = {"model": record.model, "curve": spec.curve_label(record.curve_params),
               "label": spec.legend_label(record.curve_params)}
        row.update({name: record.params[name] for name in SHARED[3:]})
        # a knob newer than the record: the record's code ran what the knob's default still runs
        row.update({knob.name: record.params.get(knob.name, knob.default) for knob in spec.knobs})
        row.update({name: getattr(record, name) for name in MEASURES})
        row["disk_radius"] = spec.disk_radius(record.params)
        row["temperature_points"] = record.settings.get("temperature_points")
        plastic = spec.plastic(record.results)
        row["plastic"] = None if plastic is None else int(plastic)
        row["tolerance"] = record.tolerance_text
        row["predicted_error"] = (record.tolerance or {}).get("predicted_error")
        if "standard_error_predicted" in (record.tolerance or {}):  # a bound relative to the sample mean's error
            row["standard_error_predicted"] = record.tolerance["standard_error_predicted"]
        clash = sorted(set(record.results) & set(row))
        if clash:
            raise ValueError(f"{path}: model {record.model}'s result {clash[0]!r} has the name of a shared column")
        row.update(record.results)
        row.update({TAG_PREFIX + key: value for key, value in record.tags.items()})
        self.results["rows"].append(row)

    def _conclude(self):
        rows = self.results["rows"]
        rows.sort(key=lambda r: (r["model"], size_of(r), r["temperature"], r["impact_velocity"], r["seed"]))
        columns = list(SHARED)
        for row in rows:
            columns += [key for key in row if key not in columns]
        self.results["columns"] = columns


def size_of(row):
    """The value of the row's resolution knob (radius, modes), 0 for a model without one."""
    knob = models.get(row["model"]).size_knob
    return (row.get(knob) or 0) if knob else 0
