"""Sphinx extension: load MathJax on every page of the book.

Sphinx adds the MathJax script only to pages that contain math of their own.
Chapter titles such as "the resolvent $\\Phi$" also appear in the sidebar and
in the previous/next links of *other* pages; on a page without math of its
own those titles would show raw TeX. The "always" assets policy makes Sphinx
add MathJax (the offline copy from sphinx-mathjax-offline) to every page.
"""


def setup(app):
    app.set_html_assets_policy("always")
    return {"parallel_read_safe": True, "parallel_write_safe": True}
