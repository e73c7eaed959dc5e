"""The impact record: what a model's run returns (ImpactResult) and the record it becomes
(ImpactRecord, FILE.json, the same schema diskimpact.impact/2 for every model).

    types       the record's types, its schema name, its units tables
    validation  what checks a result and a record (schemas/record.schema.json, then the rest)
    builder     build_record: a run's result -> its record
    files       the files of a record, written atomically; load_record reads one back
    provenance  which software and which commit produced a record

The LAMMPS data file beside each record is written by diskimpact.lammps_data.
"""

from .builder import build_record
from .files import load_record, output_paths, series_arrays, staged_trajectory, write_outputs
from .provenance import SOURCE_PATHS, git_commit, software_versions
from .types import (CONFIGURATION_KEYS, OLD_SCHEMAS, RECORD_UNITS, REQUIRED_KEYS, SCHEMA, SERIES_KEYS,
                    SERIES_UNITS, SHARED_MEASURES, Configuration, ImpactRecord, ImpactResult, Measures,
                    RecordError, param_units)
from .validation import (MAX_COMPRESSION, MAX_COR, MAX_WALL_SECONDS, check_result, measure_problems,
                         record_problems, record_schema, schema_problems)

__all__ = [
    "CONFIGURATION_KEYS", "MAX_COMPRESSION", "MAX_COR", "MAX_WALL_SECONDS", "OLD_SCHEMAS", "RECORD_UNITS",
    "REQUIRED_KEYS", "SCHEMA", "SERIES_KEYS", "SERIES_UNITS", "SHARED_MEASURES", "SOURCE_PATHS",
    "Configuration", "ImpactRecord", "ImpactResult", "Measures", "RecordError",
    "build_record", "check_result", "git_commit", "load_record", "measure_problems", "output_paths",
    "param_units", "record_problems", "record_schema", "schema_problems", "series_arrays",
    "software_versions", "staged_trajectory", "write_outputs",
]
