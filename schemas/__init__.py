"""The JSON Schemas of config.yaml (config.schema.yaml) and of an impact record
(record.schema.json), shipped as package data: diskimpact.paths.schema.

A regular package, not a namespace one: setuptools' editable install cannot import a namespace
package mapped under a regular one (pypa/setuptools#4943).
"""
