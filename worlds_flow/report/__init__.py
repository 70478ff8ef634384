"""Self-contained HTML reports: one run (`worlds report RUN_ID`) and one benchmark
(`worlds eval report RESULTS --html`). `collect` gathers what the runner recorded; `html` fills the
templates in `templates/` (inline CSS and JS, images as data URIs: the file opens from disk)."""
