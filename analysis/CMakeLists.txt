# Post-processors (issue 5): library + command-line front ends.  Filled in by the analysis work.
