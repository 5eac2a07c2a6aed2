"""uuvtrack's Python side: figures (``uuvtrack.plots``) and an HTML report
(``uuvtrack.report``) for the output folders the C++ CLI writes; ``uuvtrack.render``
does both. Kept free of imports so that ``import uuvtrack`` stays cheap."""
