# Calibration and validation against measured tests (issue 21): a cell parameter set fitted from HPPC
# files (conf/calibration/<cell>.yaml -> conf/battery/cell/<cell>.yaml, committed), a module's group
# differences fitted from one test (conf/validation/groups/<name>.yaml, committed), and each
# conf/validation/<name>.yaml replayed through the model:
#
#     snakemake --cores 1 results/validation/cell_1c/summary.json
#
# A changed data file, format or calibration file reruns the fit and what depends on it (inputs); a
# changed fit or replay code reruns them too (the code param); nothing else does.

VALIDATION = measurement_plan(CONF, CACHE)
CALIBRATIONS = VALIDATION["calibrations"]
GROUP_FITS = VALIDATION["group_fits"]
VALIDATIONS = VALIDATION["validations"]


wildcard_constraints:
    cell="|".join(CALIBRATIONS) or "^$",
    groups="|".join(GROUP_FITS) or "^$",
    validation="|".join(VALIDATIONS) or "^$",


rule calibrate_cell:
    """OCV, R0, R1, tau1 (SOC x T) and the capacity from the HPPC files; the heat from a thermocouple test."""
    input:
        settings=lambda w: os.path.join(CONF, "calibration", f"{CALIBRATIONS[w.cell]['file']}.yaml"),
        data=lambda w: CALIBRATIONS[w.cell]["data"],
        formats=lambda w: CALIBRATIONS[w.cell]["formats"],
    output:
        cell=os.path.join(CONF, "battery", "cell", "{cell}.yaml"),
        thermal=os.path.join(CONF, "battery", "thermal", "{cell}.yaml"),
        fit="results/calibration/{cell}/fit.json",
    log:
        "results/logs/calibrate_cell/{cell}.log",
    conda:
        ENV
    threads: 1
    resources:
        **RULE_RESOURCES,
    params:
        code=CODE["calibrate_cell"],
    script:
        "../scripts/calibrate_cell.py"


rule fit_groups:
    """Each series group's capacity, resistance and initial SOC against the fitted cell, from one module test."""
    input:
        settings=lambda w: os.path.join(CONF, "validation", f"{GROUP_FITS[w.groups]['validation']}.yaml"),
        data=lambda w: GROUP_FITS[w.groups]["data"],
        formats=lambda w: GROUP_FITS[w.groups]["formats"],
        cell=lambda w: os.path.join(CONF, "battery", "cell", f"{GROUP_FITS[w.groups]['cell']}.yaml"),
    output:
        os.path.join(CONF, "validation", "groups", "{groups}.yaml"),
    log:
        "results/logs/fit_groups/{groups}.log",
    conda:
        ENV
    threads: 1
    resources:
        **RULE_RESOURCES,
    params:
        code=CODE["fit_groups"],
    script:
        "../scripts/fit_groups.py"


rule validate:
    """A measured test replayed through the model: voltage, capacity and temperature errors."""
    input:
        settings=os.path.join(CONF, "validation", "{validation}.yaml"),
        data=lambda w: VALIDATIONS[w.validation]["data"],
        formats=lambda w: VALIDATIONS[w.validation]["formats"],
        cell=lambda w: os.path.join(CONF, "battery", "cell", f"{VALIDATIONS[w.validation]['cell']}.yaml"),
        thermal=lambda w: os.path.join(CONF, "battery", "thermal", f"{VALIDATIONS[w.validation]['thermal']}.yaml"),
        groups=lambda w: (
            [os.path.join(CONF, "validation", "groups", f"{VALIDATIONS[w.validation]['groups']}.yaml")]
            if VALIDATIONS[w.validation]["groups"]
            else []
        ),
    output:
        summary="results/validation/{validation}/summary.json",
        traces="results/validation/{validation}/traces.parquet",
    log:
        "results/logs/validate/{validation}.log",
    conda:
        ENV
    threads: 1
    resources:
        **RULE_RESOURCES,
    params:
        code=CODE["validate"],
    script:
        "../scripts/validate.py"


rule validation_report:
    """The report's validation section: measured against modelled, the error against time, the figures
    beside the published reference figures, and the fitted parameters with their confidence intervals."""
    input:
        summaries=[f"results/validation/{n}/summary.json" for n in VALIDATIONS],
        traces=[f"results/validation/{n}/traces.parquet" for n in VALIDATIONS],
        # the fitted parameters' tables: of each validated cell the workflow fits, in the validations' order
        fits=[
            f"results/calibration/{cell}/fit.json"
            for cell in dict.fromkeys(v["cell"] for v in VALIDATIONS.values())
            if cell in CALIBRATIONS
        ],
        reference=os.path.join(CONF, "measured", "reference_figures.yaml"),
        report_conf=os.path.join(CONF, "report.yaml"),
    output:
        table_md="report/tables/validation.md",
        table_csv="report/tables/validation.csv",
        figures=[f"report/figures/validation_{n}.png" for n in VALIDATIONS],
        data=[figure_data_path(f"report/figures/validation_{n}.png") for n in VALIDATIONS],
    log:
        "results/logs/validation_report.log",
    conda:
        ENV
    threads: 1
    resources:
        **RULE_RESOURCES,
    params:
        code=CODE["validation_report"],
    script:
        "../scripts/validation_report.py"
