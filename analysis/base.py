"""The life cycle every analysis shares (after MDAnalysis' AnalysisBase):
prepare, one call per record, conclude; the results land in `self.results`.
"""

from pathlib import Path

from diskimpact.record import RecordError, load_record


class UnreadableRecord(RecordError):
    """A record the analysis cannot use, the message naming the file; the command line
    (`python -m diskimpact.analysis ...`) ends with it, as with any RecordError (a bad file beside
    a record too: diskimpact.record.side_files), on one line and exit status 2 (bad input)."""


def read_record(path):
    """load_record(path) for an analysis: a bad record raises UnreadableRecord, naming the file."""
    try:
        return load_record(path)
    except UnreadableRecord:
        raise
    except RecordError as error:
        raise UnreadableRecord(str(error)) from None


class RecordAnalysis:
    """Subclass and fill in `_prepare`, `_single_record`, `_conclude`.

    records: record paths (read and checked with read_record) or ImpactRecords.
    """

    def __init__(self, records):
        self.records = [read_record(r) if isinstance(r, (str, Path)) else r for r in records]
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
