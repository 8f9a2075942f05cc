"""Check that ParaView reads a particle series written by tsunagi's XdmfSeries.

usage: pvpython xdmf_paraview_check.py DIR EXPECTED_STEPS EXPECTED_POINTS_CSV FIELD,FIELD,...

Opens DIR/particles.xmf with the XDMFReader proxy (the Xdmf2 reader, which works headless),
checks the number of time steps, the number of points at each time step and that every
listed point array exists at every step. Prints what it found; exits 1 on any mismatch,
2 on bad usage or an unreadable file.
"""
import os
import sys


def main(argv):
    if len(argv) != 5:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    directory, steps_text, points_text, fields_text = argv[1:]
    try:
        expected_steps = int(steps_text)
        expected_points = [int(p) for p in points_text.split(",") if p != ""]
    except ValueError as e:
        print("bad arguments: %s" % e, file=sys.stderr)
        return 2
    fields = [f for f in fields_text.split(",") if f != ""]
    if len(expected_points) != expected_steps:
        print("bad arguments: %d point counts for %d steps"
              % (len(expected_points), expected_steps), file=sys.stderr)
        return 2

    xmf = os.path.join(directory, "particles.xmf")
    if not os.path.isfile(xmf):
        print("no such file: %s" % xmf, file=sys.stderr)
        return 2

    # Imported late so that usage errors do not pay for loading ParaView.
    from paraview import simple

    reader = simple.XDMFReader(FileNames=[xmf])
    reader.UpdatePipelineInformation()
    times = reader.TimestepValues
    if times is None:
        times = []
    elif not hasattr(times, "__len__"):  # a single step comes back as a bare number
        times = [times]
    times = list(times)
    print("file: %s" % xmf)
    print("time steps: %d %s (expected %d)" % (len(times), times, expected_steps))

    ok = True
    if len(times) != expected_steps:
        print("MISMATCH: number of time steps", file=sys.stderr)
        ok = False

    for i, t in enumerate(times):
        reader.UpdatePipeline(t)
        info = reader.GetDataInformation()
        npoints = info.GetNumberOfPoints()
        arrays = sorted(reader.PointData.keys())
        want = expected_points[i] if i < len(expected_points) else None
        print("t=%s: %d points (expected %s), point arrays %s" % (t, npoints, want, arrays))
        if want is not None and npoints != want:
            print("MISMATCH: number of points at t=%s" % t, file=sys.stderr)
            ok = False
        for f in fields:
            if f not in arrays:
                print("MISMATCH: point array '%s' missing at t=%s" % (f, t), file=sys.stderr)
                ok = False

    print("OK" if ok else "FAILED")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
