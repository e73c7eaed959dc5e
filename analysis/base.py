"""The life cycle every analysis shares (after MDAnalysis' AnalysisBase):
prepare, one call per record, conclude; the results land in `self.results`.
"""

from pathlib import Path

from diskimpact.record import load_record


class RecordAnalysis:
    """Subclass and fill in `_prepare`, `_single_record`, `_conclude`."""

    def __init__(self, records):
        self.records = [load_record(r) if isinstance(r, (str, Path)) else r for r in records]
        self.paths = [Path(r) if isinstance(r, (str, Path)) else None for r in records]
        self.results = {}

    def run(self):
        self._prepare()
        for record, path in zip(self.records, self.paths):
            self._single_record(record, path)
        self._conclude()
        return self

    def _prepare(self):
        pass

    def _single_record(self, record, path):
        raise NotImplementedError

    def _conclude(self):
        pass
