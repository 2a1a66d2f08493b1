"""RTDL, the task language: the case model, parse/write, validation, the XSD, the taxonomy."""
