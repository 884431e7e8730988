#!/usr/bin/env python3
"""Helpers of bench/peers/compare.sh (standard library only).

Packings are text files, one sphere a line (`x y z r`, metres), with a
`# walls xmin xmax ymin ymax zmin zmax` header line. LIGGGHTS' input loads
along y, triaxcal along z; `rotate` maps one frame onto the other by the
cyclic permutation (x, y, z) -> (z, x, y) (a proper rotation), `unrotate`
is its inverse.

  peers.py rotate SRC DST              LIGGGHTS frame -> triaxcal frame
  peers.py unrotate SRC DST            triaxcal frame -> LIGGGHTS frame
  peers.py liggghts-inputs PACKING DIR [TYPES]  data file, mesh walls, walls.in
                                       (TYPES atom types, default 2)
  peers.py timestep PACKING FRACTION E NU RHO   print the time step [s]
  peers.py fraction PACKING DT E NU RHO         timestep_fraction giving DT
  peers.py thermo2csv LOG CSV SIGMA3_KPA        LIGGGHTS thermo -> recording
  peers.py throughput LOG              particle-timesteps/s of the last run
  peers.py table OUT.md LABEL=FILE.json ...     responses side by side
  peers.py agree TRIAXCAL.json LIGGGHTS.json    print pass|fail (tolerances of issue 8)
  peers.py sigma3 CSV JSON             add the sigma3 a run held to its responses
  peers.py plot STEM TITLE SIGMA3 A.csv LABEL_A [B.csv LABEL_B ...]
"""
import json
import math
import os
import subprocess
import sys

# Agreement tolerances of issue 8.
TOL_PHI_DEG = 1.0
TOL_PSI_DEG = 2.0
TOL_E50_REL = 0.10


def read_packing(path):
    walls, spheres = None, []
    with open(path) as f:
        for line in f:
            s = line.strip()
            if not s:
                continue
            if s.startswith('#'):
                parts = s[1:].split()
                if parts and parts[0] == 'walls':
                    walls = [float(v) for v in parts[-6:]]
                continue
            x, y, z, r = (float(v) for v in s.split()[:4])
            spheres.append((x, y, z, r))
    if walls is None:
        sys.exit('%s: no `# walls` header' % path)
    return walls, spheres


def write_packing(path, walls, spheres, note):
    with open(path, 'w') as f:
        f.write('# N %d\n# %s\n' % (len(spheres), note))
        f.write('# walls xmin xmax ymin ymax zmin zmax ' + ' '.join('%.9e' % w for w in walls) + '\n')
        for x, y, z, r in spheres:
            f.write('%.12e %.12e %.12e %.12e\n' % (x, y, z, r))


def rotate(src, dst, inverse):
    walls, spheres = read_packing(src)
    lo, hi = walls[0::2], walls[1::2]
    if not inverse:  # (x, y, z) -> (z, x, y)
        perm = (2, 0, 1)
        note = 'rotated from %s: (x, y, z) -> (z, x, y), axis y -> z' % os.path.basename(src)
    else:            # (X, Y, Z) -> (Y, Z, X)
        perm = (1, 2, 0)
        note = 'rotated from %s: (x, y, z) -> (y, z, x), axis z -> y' % os.path.basename(src)
    new_walls = []
    for d in perm:
        new_walls += [lo[d], hi[d]]
    new = [(s[perm[0]], s[perm[1]], s[perm[2]], s[3]) for s in spheres]
    write_packing(dst, new_walls, new, note)


def liggghts_inputs(packing, outdir, rho=2650.0, types=2):
    """LIGGGHTS data file (atom_style granular) and the three moving walls
    as ASCII STL squares, for a packing in LIGGGHTS' frame (axis y)."""
    walls, spheres = read_packing(packing)
    xmin, xmax, ymin, ymax, zmin, zmax = walls
    os.makedirs(outdir, exist_ok=True)
    margin = 0.010   # simulation box beyond the specimen [m]
    over = 0.005     # mesh walls reach this far past the specimen's edges [m]
    with open(os.path.join(outdir, 'packing.data'), 'w') as f:
        f.write('box packing for bench/peers (%s)\n\n' % os.path.basename(packing))
        f.write('%d atoms\n%d atom types\n\n' % (len(spheres), types))
        for lo, hi, name in ((xmin, xmax, 'x'), (ymin, ymax, 'y'), (zmin, zmax, 'z')):
            f.write('%.12e %.12e %slo %shi\n' % (lo - margin, hi + margin, name, name))
        f.write('\nAtoms\n\n')
        for i, (x, y, z, r) in enumerate(spheres, 1):
            f.write('%d 1 %.12e %.4f %.12e %.12e %.12e\n' % (i, 2.0 * r, rho, x, y, z))

    def square(name, corners):
        a, b, c, d = corners
        with open(os.path.join(outdir, name), 'w') as f:
            f.write('solid %s\n' % name)
            for tri in ((a, b, c), (a, c, d)):
                f.write('facet normal 0 0 0\nouter loop\n')
                for p in tri:
                    f.write('vertex %.12e %.12e %.12e\n' % p)
                f.write('endloop\nendfacet\n')
            f.write('endsolid %s\n' % name)

    y0, y1, z0, z1, x0, x1 = ymin - over, ymax + over, zmin - over, zmax + over, xmin - over, xmax + over
    square('wall_xp.stl', [(xmax, y0, z0), (xmax, y1, z0), (xmax, y1, z1), (xmax, y0, z1)])
    square('wall_zp.stl', [(x0, y0, zmax), (x1, y0, zmax), (x1, y1, zmax), (x0, y1, zmax)])
    square('wall_yp.stl', [(x0, ymax, z0), (x1, ymax, z0), (x1, ymax, z1), (x0, ymax, z1)])
    with open(os.path.join(outdir, 'walls.in'), 'w') as f:
        for k, v in zip(('xmin', 'xmax', 'ymin', 'ymax', 'zmin', 'zmax'), walls):
            f.write('variable %s equal %.12e\n' % (k, v))
        f.write('variable xc equal %.12e\nvariable yc equal %.12e\nvariable zc equal %.12e\n'
                % ((xmin + xmax) / 2, (ymin + ymax) / 2, (zmin + zmax) / 2))
    print('%s: %d spheres, walls %s' % (outdir, len(spheres), ' '.join('%.6g' % w for w in walls)))


def rayleigh(r_min, young, nu, rho):
    g = young / (2.0 * (1.0 + nu))
    return math.pi * r_min * math.sqrt(rho / g) / (0.1631 * nu + 0.8766)


def r_min_of(packing):
    return min(s[3] for s in read_packing(packing)[1])


def thermo_rows(log):
    """Rows of the last thermo block of a LIGGGHTS log, as dicts."""
    blocks, cols, rows = [], None, []
    with open(log) as f:
        for line in f:
            parts = line.split()
            if parts and parts[0] == 'Step':
                cols, rows = parts, []
                continue
            if cols is None:
                continue
            if line.startswith('Loop time'):
                blocks.append((cols, rows))
                cols = None
                continue
            try:
                vals = [float(v) for v in parts]
            except ValueError:
                continue
            if len(vals) == len(cols):
                rows.append(dict(zip(cols, vals)))
    if cols is not None and rows:
        blocks.append((cols, rows))
    if not blocks:
        sys.exit('%s: no thermo output' % log)
    # Concatenate all blocks (warm-up and timed runs), dropping repeated steps.
    out, seen = [], set()
    for _, rs in blocks:
        for r in rs:
            if r['Step'] not in seen:
                seen.add(r['Step'])
                out.append(r)
    return out


def thermo2csv(log, csv, sigma3_kpa):
    """Recording-format CSV (docs/design.md section 6) from the thermo columns of
    bench/peers/shear.liggghts: step, sx, sz, sy (wall stresses, Pa,
    compression positive), ytop, xwall, zwall (wall positions, m)."""
    rows = thermo_rows(log)
    walls = {}
    with open(os.path.join(os.path.dirname(log), 'walls.in')) as f:
        for line in f:
            p = line.split()
            walls[p[1]] = float(p[3])
    h0 = walls['ymax'] - walls['ymin']
    v0 = (walls['xmax'] - walls['xmin']) * h0 * (walls['zmax'] - walls['zmin'])
    with open(csv, 'w') as f:
        f.write('# recording: drained triaxial compression (DEM simulation)\n')
        f.write('# source: LIGGGHTS 3.8.0, %s\n' % os.path.basename(log))
        f.write('# confining_pressure_kPa: %g\n# measurement: global\n# specimen_shape: box\n' % sigma3_kpa)
        f.write('axial_strain,deviator_stress_kPa,volumetric_strain,radial_strain,'
                'sigma1_kPa,sigma3_kPa,sigma_x_kPa,sigma_z_kPa,step\n')
        for r in rows:
            h = r['ytop'] - walls['ymin']
            lx = r['xwall'] - walls['xmin']
            lz = r['zwall'] - walls['zmin']
            ea = (h0 - h) / h0
            ev = (v0 - lx * h * lz) / v0
            er = 1.0 - math.sqrt((1.0 - ev) / (1.0 - ea))
            s1 = r['sy'] / 1e3
            s3 = 0.5 * (r['sx'] + r['sz']) / 1e3
            f.write('%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%d\n'
                    % (ea, s1 - s3, ev, er, s1, s3, r['sx'] / 1e3, r['sz'] / 1e3, r['Step']))


def throughput(log):
    """particle-timesteps/s of the last `run` in a LIGGGHTS log, from its
    `Loop time of T on P procs for S steps with N atoms` line."""
    last = None
    with open(log) as f:
        for line in f:
            if line.startswith('Loop time of'):
                p = line.split()
                last = (float(p[3]), int(p[5]), int(p[8]), int(p[11]))
    if last is None:
        sys.exit('%s: no Loop time line' % log)
    t, procs, steps, atoms = last
    print('%.4g %d %d %d %.3f' % (atoms * steps / t, procs, steps, atoms, t))


def load(path):
    with open(path) as f:
        return json.load(f)


def fmt(v, nd):
    return 'n/a' if v is None else ('%.*f' % (nd, v))


def differences(a, b):
    """(dphi, dpsi, dE50_rel) of b against a (triaxcal first)."""
    def d(k):
        if a.get(k) is None or b.get(k) is None:
            return None
        return b[k] - a[k]
    de = None
    if a.get('E50_MPa') and b.get('E50_MPa') is not None:
        de = (b['E50_MPa'] - a['E50_MPa']) / a['E50_MPa']
    return d('phi_peak_deg'), d('psi_max_deg'), de


def agree(a_path, b_path):
    dphi, dpsi, de = differences(load(a_path), load(b_path))
    ok = (dphi is not None and abs(dphi) <= TOL_PHI_DEG and dpsi is not None and abs(dpsi) <= TOL_PSI_DEG
          and de is not None and abs(de) <= TOL_E50_REL)
    print('pass' if ok else 'fail')
    return 0 if ok else 1


def table(out, pairs):
    """Markdown table: one row per response, one column per labelled file,
    then the difference of the second from the first where there are two."""
    labels = [p.split('=', 1)[0] for p in pairs]
    data = [load(p.split('=', 1)[1]) for p in pairs]
    rows = [('phi_peak [deg]', 'phi_peak_deg', 2), ('psi_max [deg]', 'psi_max_deg', 2),
            ('E50 [MPa]', 'E50_MPa', 2), ('q_peak [kPa]', 'q_peak_kPa', 1),
            ('eps_a at peak [%]', 'axial_strain_at_peak', 2), ('phi_cs [deg]', 'phi_cs_deg', 2),
            ('eps_v at end [%]', 'volumetric_strain_at_end', 2),
            ('sigma3 held, mean [kPa]', 'sigma3_mean_kPa', 1),
            ('sigma3 held, min..max [kPa]', None, 1)]
    head = '| response | ' + ' | '.join(labels) + (' | difference | tolerance |' if len(data) == 2 else ' |')
    lines = [head, '|' + '---|' * (len(labels) + (3 if len(data) == 2 else 1))]
    tol = {'phi_peak_deg': '1 deg', 'psi_max_deg': '2 deg', 'E50_MPa': '10 %'}
    for name, key, nd in rows:
        if key is None:
            cells = ['%.1f..%.1f' % (d['sigma3_min_kPa'], d['sigma3_max_kPa']) if 'sigma3_min_kPa' in d
                     else 'n/a' for d in data]
            lines.append('| %s | %s |%s' % (name, ' | '.join(cells), ' | |' if len(data) == 2 else ''))
            continue
        scale = 100.0 if key in ('axial_strain_at_peak', 'volumetric_strain_at_end') else 1.0
        cells = [fmt(None if d.get(key) is None else d[key] * scale, nd) for d in data]
        extra = ''
        if len(data) == 2:
            a, b = data[0].get(key), data[1].get(key)
            if a is None or b is None:
                diff = 'n/a'
            elif key == 'E50_MPa':
                diff = '%+.1f %%' % (100.0 * (b - a) / a)
            else:
                diff = '%+.*f' % (nd, (b - a) * scale)
            extra = ' %s | %s |' % (diff, tol.get(key, ''))
        lines.append('| %s | %s |%s' % (name, ' | '.join(cells), extra))
    with open(out, 'w') as f:
        f.write('\n'.join(lines) + '\n')
    print('\n'.join(lines))


def sigma3_stats(csv, json_path):
    """Adds the mean/min/max lateral stress actually held (sigma3_kPa
    column of a recording) to a responses JSON, past the first 0.5 % of
    axial strain (the start-up transient of the servos)."""
    cols, vals = None, []
    with open(csv) as f:
        for line in f:
            if line.startswith('#'):
                continue
            if cols is None:
                cols = line.strip().split(',')
                continue
            vals.append([float(v) if v else float('nan') for v in line.strip().split(',')])
    ia, i3 = cols.index('axial_strain'), cols.index('sigma3_kPa')
    s3 = [v[i3] for v in vals if v[ia] >= 0.005] or [v[i3] for v in vals[1:]]
    d = load(json_path)
    d['sigma3_mean_kPa'] = sum(s3) / len(s3)
    d['sigma3_min_kPa'] = min(s3)
    d['sigma3_max_kPa'] = max(s3)
    with open(json_path, 'w') as f:
        json.dump(d, f, indent=2)


def plot(stem, title, sigma3, curves):
    """q/sigma3 and eps_v against eps_a, one figure with two panels, for
    every (csv, label) given; PNG and SVG with gnuplot."""
    def cols_of(csv):
        with open(csv) as f:
            for line in f:
                if not line.startswith('#'):
                    return line.strip().split(',')
    gp = []
    for term, ext in (('pngcairo size 1000,800 font ",11"', 'png'), ('svg size 1000,800 font ",11"', 'svg')):
        gp += ['set terminal %s' % term, "set output '%s.%s'" % (stem, ext), 'set datafile separator ","',
               'set multiplot layout 2,1 title "%s"' % title.replace('"', "'"), 'set grid', 'set key bottom right',
               'set xlabel "axial strain eps_a [%]"', 'set ylabel "q / sigma_3"']
        styles = ['lw 2 lc rgb "#1f77b4"', 'lw 2 dt 2 lc rgb "#d62728"', 'lw 2 lc rgb "#2ca02c"',
                  'lw 2 dt 2 lc rgb "#ff7f0e"']
        parts = []
        for k, (csv, label) in enumerate(curves):
            c = cols_of(csv)
            a, q = c.index('axial_strain') + 1, c.index('deviator_stress_kPa') + 1
            parts.append("'%s' every ::1 using ($%d*100):($%d/%g) with lines %s title '%s'"
                         % (csv, a, q, sigma3, styles[k % 4], label))
        gp.append('plot ' + ', '.join(parts))
        gp += ['set ylabel "volumetric strain eps_v [%] (contraction +)"', 'set key top right']
        parts = []
        for k, (csv, label) in enumerate(curves):
            c = cols_of(csv)
            a, v = c.index('axial_strain') + 1, c.index('volumetric_strain') + 1
            parts.append("'%s' every ::1 using ($%d*100):($%d*100) with lines %s title '%s'"
                         % (csv, a, v, styles[k % 4], label))
        gp += ['plot ' + ', '.join(parts), 'unset multiplot', 'unset output']
    script = stem + '.gp'
    with open(script, 'w') as f:
        f.write('\n'.join(gp) + '\n')
    subprocess.run(['gnuplot', script], check=True)


def main(argv):
    if len(argv) < 2:
        sys.exit(__doc__)
    cmd, a = argv[1], argv[2:]
    if cmd == 'rotate':
        rotate(a[0], a[1], inverse=False)
    elif cmd == 'unrotate':
        rotate(a[0], a[1], inverse=True)
    elif cmd == 'liggghts-inputs':
        liggghts_inputs(a[0], a[1], types=int(a[2]) if len(a) > 2 else 2)
    elif cmd == 'timestep':
        print('%.10e' % (float(a[1]) * rayleigh(r_min_of(a[0]), float(a[2]), float(a[3]), float(a[4]))))
    elif cmd == 'fraction':
        print('%.10f' % (float(a[1]) / rayleigh(r_min_of(a[0]), float(a[2]), float(a[3]), float(a[4]))))
    elif cmd == 'thermo2csv':
        thermo2csv(a[0], a[1], float(a[2]))
    elif cmd == 'throughput':
        throughput(a[0])
    elif cmd == 'table':
        table(a[0], a[1:])
    elif cmd == 'agree':
        return agree(a[0], a[1])
    elif cmd == 'sigma3':
        sigma3_stats(a[0], a[1])
    elif cmd == 'plot':
        plot(a[0], a[1], float(a[2]), list(zip(a[3::2], a[4::2])))
    else:
        sys.exit('peers.py: unknown command %s\n%s' % (cmd, __doc__))
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv))
