"""Analysis of impact records: tables, theory curves, fits, figures. Works on records only."""
