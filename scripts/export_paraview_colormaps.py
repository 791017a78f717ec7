"""Exports ParaView's common colour maps from its built-in presets into one preset JSON array.

Run with ParaView's interpreter:
    pvpython scripts/export_paraview_colormaps.py presets/colormaps/paraview_common.json
The maps are read from ParaView's own preset registry (vtkSMTransferFunctionPresets) and
written unchanged, in the order of COMMON_MAPS, so tfwb's ParaView importer reads them as
ParaView would.
"""
import json
import sys

from paraview import servermanager as sm

COMMON_MAPS = [
    "Cool to Warm",
    "Viridis (matplotlib)",
    "Inferno (matplotlib)",
    "Plasma (matplotlib)",
    "Magma (matplotlib)",
    "Cividis",
    "Black-Body Radiation",
    "X Ray",
    "Grayscale",
    "Rainbow Uniform",
    "Rainbow Desaturated",
    "Turbo",
    "Jet",
    "Blue Orange (divergent)",
    "Cold and Hot",
    "Warm to Cool",
    "Black, Blue and White",
    "Black, Orange and White",
    "erdc_rainbow_bright",
]


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: pvpython export_paraview_colormaps.py OUT.json")
    presets = sm.vtkSMTransferFunctionPresets.GetInstance()
    by_name = {presets.GetPresetName(i): i for i in range(presets.GetNumberOfPresets())}
    missing = [n for n in COMMON_MAPS if n not in by_name]
    if missing:
        sys.exit("ParaView has no preset named " + ", ".join(missing))
    maps = [json.loads(presets.GetPresetAsString(by_name[n])) for n in COMMON_MAPS]
    with open(sys.argv[1], "w", encoding="utf-8") as out:
        json.dump(maps, out, indent=1)
        out.write("\n")


if __name__ == "__main__":
    main()
