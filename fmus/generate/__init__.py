"""Everything an FMU says about its variables, written from the one table of its model.

Each model folder fmus/<Model>/ holds model.toml (the table: names, value references, units,
start values, bounds, dependencies) and model.c (the equations). From model.toml this package
writes, into a build folder:

- config.h: the GUID, the sizes and one enum constant per value reference (VR_q1, VB_stuck1);
- variables.c: the C variable table that the FMI glue checks every call against;
- modelDescription.xml: the FMI 2.0 model description;
- fmi3/modelDescription.xml and fmi3/buildDescription.xml: those of the FMI 3.0 twin;

and the variable tables of docs/models.md (between the markers it finds there). One module per
file written: config_h, variables_c, fmi2_xml, fmi3_xml, docs_md; model reads the table, units
its units, markup holds what the XML and Markdown share, __main__ the command line (run from
the repository's root):

    python -m fmus.generate build fmus/TwoLinkArm fmus/build/TwoLinkArm/gen 2026-12-15T02:57:13Z
    python -m fmus.generate docs docs/models.md fmus/TwoLinkArm fmus/HarmonicDrive ...
    python -m fmus.generate docs --check docs/models.md fmus/TwoLinkArm ...

GENERATION_DATE (generationDateAndTime) is the date of the last commit that changed fmus/, the
Makefile or pyproject.toml (the Makefile's FMU_INPUTS), so that a rebuild writes the same files
until one of those changes; fmus/fmus.toml gives author, copyright and license, pyproject.toml
the version. The format of model.toml is described in fmus/README.md. A malformed table stops with one
line naming the file, the variable and the field, and exit code 2.
"""
