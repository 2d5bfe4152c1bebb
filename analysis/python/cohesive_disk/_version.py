# The project's version, in one place: CMakeLists.txt reads it for project(VERSION), and
# pyproject.toml for the package's metadata.
__version__ = "0.2"
