"""The JSON schemas of the config and the record, shipped with the package as data (diskimpact.paths.schema)."""
