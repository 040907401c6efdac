# Reliability tests (issue 7, docs/reliability.md): crash-safe saving, the isolated mesh importer.
