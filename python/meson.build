# The Python package for `pip install .` (-Dpython_package=true; lib/meson.build puts
# libneatm.so beside these).
py.install_sources(files('neatm/__init__.py', 'neatm/_lib.py', 'neatm/core.py'),
  subdir : 'neatm', install_tag : 'python-runtime')
