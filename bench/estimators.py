#!/usr/bin/python3
"""Equal-time comparison of photon-mapper settings against two long references, through
the Python module: each run renders SCENE for --time seconds and is compared with both
references.

    PYTHONPATH=build/python /usr/bin/python3 bench/estimators.py --scene S.xml \\
        --ref A.pfm --ref B.pfm [--time 60] [--res 128] [--spp 4 (0: the scene's own)] \\
        LABEL:ESTIMATE[:name=value,...] ...

e.g.  beams100k:beams:beamPhotons=100000   bre:beam   b2d:beams2d:beamRadius=0.005

Columns: passes, seconds, beams per pass and the last pass's radius (photon beams), then
the relMSE against the references (the mean of the two), and the same less the
references' own noise (half their relMSE to each other), since E[relMSE(X, ref)] is
relMSE(X, truth) plus the reference's noise. The "trimmed" columns drop the --drop
(default 16) pixels of largest error from every comparison, references' included: a
few pixels where a camera sample happens to see a small bright light (the same pixel
samples in every run of one seed and sample count) can otherwise outweigh the rest of
the image. Then the march's step (stepSize, automatic or as given), and the seconds of
photon tracing, kd-tree builds and the beam estimates' radii and query structures, summed
over the passes.
"""
import argparse

import numpy as np

import haze


def errors(image, reference, drop):
    e = np.sort(((image - reference) ** 2 / (reference ** 2 + 0.01)).mean(axis=2).ravel())
    return e.mean(), e[:-drop].mean() if drop else e.mean()


def value(text):
    for kind in (int, float):
        try:
            return kind(text)
        except ValueError:
            pass
    return {"true": True, "false": False}.get(text, text)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--scene", required=True)
    ap.add_argument("--ref", action="append", required=True, help="twice: two references")
    ap.add_argument("--time", type=float, default=60)
    ap.add_argument("--res", type=int, default=128)
    ap.add_argument("--spp", type=int, default=4,
                    help="the scene's sampleCount (-D spp); 0: the scene's own")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--drop", type=int, default=16)
    ap.add_argument("runs", nargs="+")
    args = ap.parse_args()
    if len(args.ref) != 2:
        ap.error("--ref takes two references")
    ref_a, ref_b = (haze.read_image(r) for r in args.ref)
    noise, noise_trimmed = (x / 2 for x in errors(ref_a, ref_b, args.drop))
    print(f"{args.scene} at {args.res}x{args.res}, {args.time:g} s each, "
          f"{f'-D spp={args.spp}' if args.spp > 0 else 'its own sampleCount'}; "
          f"references' noise {noise:.6f}, trimmed {noise_trimmed:.6f}")
    print(f"{'run':14} {'passes':>6} {'s':>5} {'beams':>7} {'radius':>7} {'relMSE':>9} "
          f"{'-noise':>9} {'trimmed':>9} {'-noise':>9} {'step':>8} {'trace':>6} {'kd':>6} "
          f"{'build':>6}")
    defines = {"res": args.res, **({"spp": args.spp} if args.spp > 0 else {})}
    scene = haze.load(args.scene, defines=defines)
    for run in args.runs:
        label, estimate, *rest = run.split(":")
        params = {"volumeEstimate": estimate}
        for nv in rest[0].split(",") if rest else []:
            name, v = nv.split("=")
            params[name] = value(v)
        image = scene.render(integrator="photonmapper", time=args.time, seed=args.seed,
                             params=params)
        st = scene.last_stats
        (a, at), (b, bt) = errors(image, ref_a, args.drop), errors(image, ref_b, args.drop)
        rel, trimmed = (a + b) / 2, (at + bt) / 2
        print(f"{label:14} {st['passes']:6d} {st['seconds']:5.1f} {st.get('beams', 0):7.0f} "
              f"{st.get('beamRadius', 0):7.4f} {rel:9.6f} {rel - noise:9.6f} {trimmed:9.6f} "
              f"{trimmed - noise_trimmed:9.6f} {st.get('stepSize', 0):8.5f} "
              f"{st.get('photonTraceSeconds', 0):6.2f} {st.get('kdBuildSeconds', 0):6.2f} "
              f"{st.get('beamBuildSeconds', 0):6.2f}", flush=True)


if __name__ == "__main__":
    main()
