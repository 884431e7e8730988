#!/usr/bin/env python3
"""Helpers of bench/foreign/make_recordings.sh (standard library only).

The cases, their LIGGGHTS models and hidden values live here (CASES), so
the shell script, the model files and truth.json cannot disagree.
Packings are bench/peers/peers.py's text format (`x y z r` a line, metres,
a `# walls xmin xmax ymin ymax zmin zmax` header), in LIGGGHTS' frame
(axis y).

  foreign.py cases                        the case names, one a line
  foreign.py count CASE RATIO             spheres for D/d50 = RATIO
  foreign.py hd CASE                      the case's H/D
  foreign.py types CASE                   the case's LIGGGHTS atom types (3, or 4 with soft spheres)
  foreign.py loose N HD SEED OUT          a loose random packing (solid fraction 0.33)
  foreign.py prep-steps LOOSE DT VMAX     consolidation steps for a loose packing
  foreign.py model CASE SET OUT           the case's LIGGGHTS model file
  foreign.py packing DUMP LOG OUT [SIG3]  consolidated packing from final.dump + log
                                          (fails if a wall stress is 2 % off SIG3 [Pa])
  foreign.py record DIR CSV SIGMA3_KPA STRAIN ROWS SEED
                                          concealed recording of the shear run in DIR
  foreign.py truth SET OUT PARTICLES SEEDS_JSON   truth.json of a set
  foreign.py table                        cases, probe and hidden values (markdown)
"""
import json
import math
import os
import random
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, '..', 'peers'))
import peers  # noqa: E402  (read_packing, write_packing, thermo_rows)

# Material of every case (bench/peers/compare.sh's): E 1e8 Pa, nu 0.25,
# restitution 0.5, sliding friction 0.5 between spheres, rho 2650, walls
# of the same E and nu. Radii uniform (by number) in 0.5-1.0 mm.
E, NU, RESTITUTION, MU, RHO = 1e8, 0.25, 0.5, 0.5, 2650.0
R_MIN, R_MAX = 0.5e-3, 1.0e-3
# d50 by mass of diameters uniform by number in [1, 2] mm: the mass passing
# is (d^4 - 1) / 15, one half at d = 8.5^(1/4) mm.
D50 = 8.5 ** 0.25 * 1e-3
MEAN_SPHERE_VOLUME = math.pi / 6.0 * (2.0 ** 4 - 1.0) / 4.0 * 1e-9   # m^3
POROSITY_GUESS = 0.37  # porosity at shear, to size a specimen before it is made

# Catalog probe values (study/diagnosis/catalog.cpp) for the README and
# truth.json: the hidden values are at least 40 % away from them.
PROBES = {
    'rolling_resistance': ('material.rolling_friction', 0.3),
    'cohesion': ('material.cohesion_kPa', 150.0),
    'end_restraint': ('boundary.platen_friction', 0.6),
}

# Hidden values per set. cohesion: LIGGGHTS' cohesion sjkr energy density k
# [J/m^3]; its adhesion k * (contact area) relates to triaxcal's
# c pi R*^2 by c ~ 2 k delta / R* (see README). linear_contact: the
# characteristic velocity [m/s] of LIGGGHTS' model hooke, which sets its
# constant stiffness (kn_mean in truth.json).
CASES = {
    'control': {'hd': 2.0, 'effect': 'none', 'catalog': None, 'values': {'tuning': {}, 'test': {}}},
    'rolling_resistance': {'hd': 2.0, 'effect': 'rolling_resistance', 'catalog': True,
                           'values': {'tuning': {'mu_r': 0.15}, 'test': {'mu_r': 0.45}}},
    'cohesion': {'hd': 2.0, 'effect': 'cohesion', 'catalog': True,
                 'values': {'tuning': {'cohesion_energy_density_J_m3': 2.2e6},
                            'test': {'cohesion_energy_density_J_m3': 3.0e6}}},
    'end_restraint': {'hd': 1.0, 'effect': 'end_restraint', 'catalog': True,
                      'values': {'tuning': {'platen_friction': 0.3}, 'test': {'platen_friction': 0.9}}},
    'linear_contact': {'hd': 2.0, 'effect': 'linear_contact', 'catalog': False,
                       'values': {'tuning': {}, 'test': {}}},
    # A second hidden value per in-catalog effect (its packings have their own
    # seeds: the cases' places in CASES): the other side of the probe where
    # the first case's value is above it, or a weaker effect.
    'rolling_resistance_2': {'hd': 2.0, 'effect': 'rolling_resistance', 'catalog': True,
                             'values': {'tuning': {'mu_r': 0.7}, 'test': {'mu_r': 0.1}}},
    'cohesion_2': {'hd': 2.0, 'effect': 'cohesion', 'catalog': True,
                   'values': {'tuning': {'cohesion_energy_density_J_m3': 5.0e6},
                              'test': {'cohesion_energy_density_J_m3': 1.5e6}}},
    'end_restraint_2': {'hd': 1.0, 'effect': 'end_restraint', 'catalog': True,
                        'values': {'tuning': {'platen_friction': 1.0}, 'test': {'platen_friction': 0.2}}},
    # An out-of-catalog effect added once the catalog was final (issue 16,
    # README.md): friction on the four lateral walls (a rigid-walled cell,
    # the platens smooth).
    'lateral_friction': {'hd': 2.0, 'effect': 'lateral_friction', 'catalog': False,
                         'values': {'tuning': {'lateral_friction': 0.15}, 'test': {'lateral_friction': 0.25}}},
    # A second one (README.md): the finer grains of a softer mineral, every
    # sphere below a diameter (by number, (d - 1 mm) / 1 mm of them) with a
    # lower Young's modulus, through consolidation and shear alike. One E
    # cannot be both grains' stiffness.
    'soft_fines': {'hd': 2.0, 'effect': 'soft_fines', 'catalog': False,
                   'values': {'tuning': {'soft_below_diameter_mm': 1.4, 'soft_young_modulus_MPa': 40.0},
                              'test': {'soft_below_diameter_mm': 1.5, 'soft_young_modulus_MPa': 25.0}}},
}
# linear_contact: constant normal stiffness kn of a mean pair (d = 1.5 mm),
# per set [N/m]; the characteristic velocity giving it is derived below.
LINEAR_KN = {'tuning': 1.0e4, 'test': 1.4e4}
# Packing seed of a test: SET_SEEDS[set] + 1000 * (case's place in CASES,
# from 1) + the confining pressure in kPa; the noise seed is that + 500.
SET_SEEDS = {'tuning': 100000, 'test': 200000, 'smoke': 900000}


def effective_modulus():
    return 1.0 / (2.0 * (1.0 - NU * NU) / E)


def mean_pair():
    """R* [m] and m* [kg] of two spheres of diameter 1.5 mm."""
    r = 0.75e-3
    m = RHO * 4.0 / 3.0 * math.pi * r ** 3
    return r / 2.0, m / 2.0


def hooke_kn(v):
    """kn of LIGGGHTS' model hooke (normal_model_hooke.h) for the mean pair."""
    reff, meff = mean_pair()
    y = effective_modulus()
    return 16.0 / 15.0 * math.sqrt(reff) * y * (15.0 * meff * v * v / (16.0 * math.sqrt(reff) * y)) ** 0.2


def hooke_velocity(kn):
    """The characteristic velocity giving hooke_kn(v) = kn."""
    reff, meff = mean_pair()
    y = effective_modulus()
    a = 16.0 / 15.0 * math.sqrt(reff) * y
    return math.sqrt((kn / a) ** 5 * 16.0 * math.sqrt(reff) * y / (15.0 * meff))


def effect(case):
    return CASES[case]['effect']


def hidden(case, set_name):
    v = dict(CASES[case]['values'].get(set_name if set_name in ('tuning', 'test') else 'tuning', {}))
    if effect(case) == 'linear_contact':
        kn = LINEAR_KN['tuning' if set_name not in LINEAR_KN else set_name]
        v = {'characteristic_velocity_m_s': hooke_velocity(kn), 'kn_mean_pair_N_m': kn}
    if effect(case) == 'soft_fines':
        d = v['soft_below_diameter_mm']
        # Diameters uniform by number in [1, 2] mm: a share d - 1 of the
        # spheres, (d^4 - 1) / 15 of the mass.
        v['soft_share_by_number'] = round(d - 1.0, 4)
        v['soft_share_by_mass'] = round((d ** 4 - 1.0) / 15.0, 4)
    return v


def atom_types(case):
    """Atom types of the case's LIGGGHTS runs: 1 spheres, 2 lateral walls,
    3 platens, and 4 the soft spheres of soft_fines."""
    return 4 if effect(case) == 'soft_fines' else 3


def mean_contact(p, porosity=0.38, coordination=5.0):
    """Estimated overlap delta [m] and Hertz tangent stiffness [N/m] of a
    mean contact (d = 1.5 mm, R* = 0.375 mm) at mean stress p [Pa]: mean
    contact force F = p pi d^2 / ((1 - n) Z) (from p = N_c F d / (3 V)), with
    n = 0.38 and Z = 5 assumed, and Hertz F = 4/3 E* sqrt(R*) delta^1.5."""
    reff = mean_pair()[0]
    es = effective_modulus()
    force = p * math.pi * (1.5e-3) ** 2 / ((1.0 - porosity) * coordination)
    delta = (3.0 * force / (4.0 * es * math.sqrt(reff))) ** (2.0 / 3.0)
    return delta, 2.0 * es * math.sqrt(reff * delta)


def equivalents(case, set_name, pressures=(50, 100, 200)):
    """The hidden value in the catalog's terms, estimated at each pressure
    [kPa] (README.md): cohesion, c of triaxcal's F_a = c pi R*^2 giving
    sjkr's k pi a^2 at the mean contact, a^2 = 2 R* delta, c = 2 k delta / R*;
    linear_contact, the confining pressure at which a Hertz mean contact has
    the case's constant stiffness."""
    v = hidden(case, set_name)
    reff = mean_pair()[0]
    if effect(case) == 'cohesion':
        k = v['cohesion_energy_density_J_m3']
        return {'cohesion_kPa_equivalent': {str(p): round(2.0 * k * mean_contact(p * 1e3)[0] / reff / 1e3, 1)
                                            for p in pressures}}
    if effect(case) == 'linear_contact':
        kn, p = v['kn_mean_pair_N_m'], 1e3
        while mean_contact(p)[1] < kn:
            p *= 1.01
        return {'hertz_equivalent_pressure_kPa': round(p / 1e3)}
    return {}


def count(case, ratio):
    """Spheres for a specimen of width ratio * d50 at the case's H/D."""
    w = ratio * D50
    vol = w * w * CASES[case]['hd'] * w
    return int(math.ceil(vol * (1.0 - POROSITY_GUESS) / MEAN_SPHERE_VOLUME))


def loose(n, hd, seed, out, fraction=0.33):
    """n spheres, radii uniform in [R_MIN, R_MAX], placed at random without
    overlap (largest first) in a box of solid fraction `fraction`, H/D hd
    along y."""
    rng = random.Random(seed)
    radii = sorted((0.5 * rng.uniform(2 * R_MIN, 2 * R_MAX) for _ in range(n)), reverse=True)
    solid = sum(4.0 / 3.0 * math.pi * r ** 3 for r in radii)
    w = (solid / fraction / hd) ** (1.0 / 3.0)
    lx, ly, lz = w, hd * w, w
    cell = 2.0 * R_MAX
    nx, ny, nz = (max(1, int(l / cell)) for l in (lx, ly, lz))
    grid = {}
    placed = []
    for r in radii:
        for attempt in range(200000):
            x = rng.uniform(r, lx - r)
            y = rng.uniform(r, ly - r)
            z = rng.uniform(r, lz - r)
            i, j, k = min(int(x / lx * nx), nx - 1), min(int(y / ly * ny), ny - 1), min(int(z / lz * nz), nz - 1)
            ok = True
            for di in (-1, 0, 1):
                for dj in (-1, 0, 1):
                    for dk in (-1, 0, 1):
                        for (px, py, pz, pr) in grid.get((i + di, j + dj, k + dk), ()):
                            if (px - x) ** 2 + (py - y) ** 2 + (pz - z) ** 2 < (pr + r) ** 2:
                                ok = False
                                break
                        if not ok:
                            break
                    if not ok:
                        break
                if not ok:
                    break
            if ok:
                grid.setdefault((i, j, k), []).append((x, y, z, r))
                placed.append((x, y, z, r))
                break
        else:
            sys.exit('foreign.py loose: could not place sphere %d of %d' % (len(placed) + 1, n))
    peers.write_packing(out, [0.0, lx, 0.0, ly, 0.0, lz], placed,
                        'loose random packing, seed %d, solid fraction %.3f' % (seed, fraction))


def model(case, set_name, out):
    """LIGGGHTS model file: material properties for 3 atom types (1 spheres,
    2 lateral walls, 3 platens) and the pair style. MU (sliding friction of
    the spheres), MUP (platen friction) and MUL (lateral wall friction) are
    index variables a caller may set first (consolidate.liggghts sets MU to
    the preparation friction and MUP and MUL 0)."""
    v = hidden(case, set_name)
    mup = v.get('platen_friction', 0.0)
    mul = v.get('lateral_friction', 0.0)
    lines = ['# LIGGGHTS model file written by bench/foreign/foreign.py',
             'variable MU  index %g' % MU, 'variable MUP index %g' % mup, 'variable MUL index %g' % mul]
    if effect(case) == 'soft_fines':
        # Type 4: the spheres below the diameter (by mass, rho 2650, the
        # data file's density), softer and otherwise type 1's.
        r = 0.5e-3 * v['soft_below_diameter_mm']
        lines += ['variable softfine atom "mass < %.9e"' % (RHO * 4.0 / 3.0 * math.pi * r ** 3),
                  'group softfines variable softfine', 'set group softfines type 4']
        es = 1e6 * v['soft_young_modulus_MPa']
        lines += ['fix pE  all property/global youngsModulus peratomtype %g %g %g %g' % (E, E, E, es),
                  'fix pnu all property/global poissonsRatio peratomtype %g %g %g %g' % (NU, NU, NU, NU),
                  'fix pe  all property/global coefficientRestitution peratomtypepair 4 ' +
                  ' '.join(['%g' % RESTITUTION] * 16),
                  'fix pmu all property/global coefficientFriction peratomtypepair 4 ${MU} ${MUL} ${MUP} ${MU} '
                  '${MUL} 0 0 ${MUL} ${MUP} 0 0 ${MUP} ${MU} ${MUL} ${MUP} ${MU}']
    else:
        lines += ['fix pE  all property/global youngsModulus peratomtype %g %g %g' % (E, E, E),
                  'fix pnu all property/global poissonsRatio peratomtype %g %g %g' % (NU, NU, NU),
                  'fix pe  all property/global coefficientRestitution peratomtypepair 3 ' +
                  ' '.join(['%g' % RESTITUTION] * 9),
                  'fix pmu all property/global coefficientFriction peratomtypepair 3 ${MU} ${MUL} ${MUP} ${MUL} 0 0 '
                  '${MUP} 0 0']
    style = 'hertz tangential history'
    if effect(case) == 'rolling_resistance':
        lines.append('fix pmr all property/global coefficientRollingFriction peratomtypepair 3 %g 0 0 0 0 0 0 0 0'
                     % v['mu_r'])
        style += ' rolling_friction epsd2'
    elif effect(case) == 'cohesion':
        lines.append('fix pced all property/global cohesionEnergyDensity peratomtypepair 3 %g 0 0 0 0 0 0 0 0'
                     % v['cohesion_energy_density_J_m3'])
        style += ' cohesion sjkr'
    elif effect(case) == 'linear_contact':
        lines.append('fix pcv all property/global characteristicVelocity scalar %.6g' % v['characteristic_velocity_m_s'])
        style = 'hooke tangential history'
    lines.append('pair_style gran model %s' % style)
    with open(out, 'w') as f:
        f.write('\n'.join(lines) + '\n')


def log_line(log, key):
    with open(log) as f:
        for line in f:
            p = line.split()
            if p and p[0] == key:
                return [float(x) for x in p[1:]]
    sys.exit('%s: no %s line' % (log, key))


def packing(dump, log, out, sigma3=None):
    walls = log_line(log, 'final_walls')
    stress = log_line(log, 'final_stress')
    if sigma3 is not None and any(abs(s - sigma3) > 0.02 * sigma3 for s in stress):
        sys.exit('%s: wall stresses %s Pa at the end of consolidation, not within 2 %% of %g'
                 % (log, ' '.join('%.4g' % s for s in stress), sigma3))
    spheres, lines = [], open(dump).read().split('\n')
    i = next(k for k, l in enumerate(lines) if l.startswith('ITEM: ATOMS'))
    for l in lines[i + 1:]:
        p = l.split()
        if len(p) == 5:
            spheres.append(tuple(float(x) for x in p[1:5]))
    peers.write_packing(out, walls, spheres, 'consolidated in LIGGGHTS 3.8, wall stresses %s Pa'
                        % ' '.join('%.4g' % s for s in stress))
    vs = sum(4.0 / 3.0 * math.pi * s[3] ** 3 for s in spheres)
    v = (walls[1] - walls[0]) * (walls[3] - walls[2]) * (walls[5] - walls[4])
    print('%d spheres, porosity %.4f, walls %s mm, stresses %s kPa'
          % (len(spheres), 1.0 - vs / v, ' x '.join('%.2f' % (1e3 * (walls[2 * k + 1] - walls[2 * k])) for k in range(3)),
             ' '.join('%.1f' % (s / 1e3) for s in stress)))


def interp(xs, ys, x):
    if x <= xs[0]:
        return ys[0]
    for k in range(1, len(xs)):
        if xs[k] >= x:
            t = (x - xs[k - 1]) / (xs[k] - xs[k - 1]) if xs[k] > xs[k - 1] else 0.0
            return ys[k - 1] + t * (ys[k] - ys[k - 1])
    return ys[-1]


def record(run_dir, csv, sigma3_kpa, strain, nrows, seed, q_noise=0.005, ev_noise=2e-5):
    """The concealed recording: eps_a, q, eps_v of the shear run in run_dir
    (bench/peers/shear.liggghts' thermo columns), resampled to nrows + 1
    evenly spaced axial strains from 0 to `strain`, with Gaussian noise
    (q_noise * q_peak on q, ev_noise on eps_v) from `seed`."""
    rows = peers.thermo_rows(os.path.join(run_dir, 'log.liggghts'))
    walls, spheres = peers.read_packing(os.path.join(run_dir, 'packing.txt'))
    xmin, xmax, ymin, ymax, zmin, zmax = walls
    h0 = ymax - ymin
    v0 = (xmax - xmin) * h0 * (zmax - zmin)
    ea, q, ev = [], [], []
    for r in rows:
        h = r['ytop'] - ymin
        ea.append((h0 - h) / h0)
        ev.append((v0 - (r['xwall'] - xmin) * h * (r['zwall'] - zmin)) / v0)
        q.append((r['sy'] - 0.5 * (r['sx'] + r['sz'])) / 1e3)
    if ea[-1] < strain * (1.0 - 1e-6):
        sys.exit('%s: the run reached eps_a = %.4f, short of %.4f' % (run_dir, ea[-1], strain))
    vs = sum(4.0 / 3.0 * math.pi * s[3] ** 3 for s in spheres)
    n = 1.0 - vs / v0
    rng = random.Random(seed)
    grid = [strain * k / nrows for k in range(nrows + 1)]
    qs = [interp(ea, q, x) for x in grid]
    evs = [interp(ea, ev, x) for x in grid]
    sq = q_noise * max(qs)
    with open(csv, 'w') as f:
        f.write('# recording: drained triaxial compression\n')
        f.write('# material: spheres (LIGGGHTS 3.8, case withheld)\n')
        f.write('# source: LIGGGHTS 3.8 (bench/foreign/make_recordings.sh, effect withheld)\n')
        f.write('# confining_pressure_kPa: %g\n' % sigma3_kpa)
        f.write('# initial_void_ratio: %.4f\n' % (n / (1.0 - n)))
        f.write('# measurement: global\n# specimen_shape: box\n')
        f.write('# specimen_width_mm: %.2f\n' % (1e3 * (xmax - xmin)))
        f.write('# specimen_depth_mm: %.2f\n' % (1e3 * (zmax - zmin)))
        f.write('# specimen_height_mm: %.2f\n' % (1e3 * h0))
        f.write('# drainage: drained\n')
        f.write('axial_strain,deviator_stress_kPa,volumetric_strain\n')
        for k, x in enumerate(grid):
            dq = rng.gauss(0.0, sq) if k > 0 else 0.0
            de = rng.gauss(0.0, ev_noise) if k > 0 else 0.0
            f.write('%.5f,%.2f,%.6f\n' % (x, qs[k] + dq, evs[k] + de))
    print('%s: e0 %.4f, q_peak %.1f kPa, eps_v end %+.4f' % (os.path.basename(csv), n / (1.0 - n), max(qs), evs[-1]))


def truth(set_name, out, particles, seeds):
    """truth.json of a set: the cases made now, kept beside those an earlier
    call made (a later --cases run adds to the file)."""
    d = {'set': set_name, 'format': 'bench/foreign/README.md', 'cases': {}}
    if os.path.exists(out):
        with open(out) as f:
            d['cases'] = json.load(f).get('cases', {})
    for case, c in CASES.items():
        if case not in seeds:
            continue
        old = d['cases'].get(case, {}).get('seeds')
        if isinstance(old, dict):
            seeds[case] = dict(old, **seeds[case])
        entry = {'effect': c['effect'], 'in_catalog': c['catalog'], 'hidden': hidden(case, set_name),
                 'hidden_in_catalog_terms': equivalents(case, set_name),
                 'height_over_width': c['hd'], 'particles': particles.get(case), 'seeds': seeds[case],
                 'expected': ('no effect' if c['effect'] == 'none' else
                              c['effect'] if c['catalog'] else 'an effect outside the catalog')}
        if effect(case) in PROBES:
            key, probe = PROBES[effect(case)]
            entry['catalog_key'] = key
            entry['catalog_probe'] = probe
        d['cases'][case] = entry
    d['grain_crushing'] = 'not made: LIGGGHTS 3.8 has no contact model for breakage'
    with open(out, 'w') as f:
        json.dump(d, f, indent=2, sort_keys=True)
        f.write('\n')


def table():
    print('| case | LIGGGHTS model | catalog probe | tuning | test |')
    print('|---|---|---|---|---|')
    for case, c in CASES.items():
        probe = '%s = %g' % PROBES[effect(case)] if effect(case) in PROBES else ('none (control)' if case == 'control' else 'not in the catalog')
        cells = []
        for s in ('tuning', 'test'):
            v = hidden(case, s)
            eq = equivalents(case, s)
            txt = ', '.join('%s = %.4g' % kv for kv in v.items()) or '-'
            if 'cohesion_kPa_equivalent' in eq:
                txt += ' (c ~ %s kPa at 50/100/200 kPa)' % ' / '.join('%g' % x for x in eq['cohesion_kPa_equivalent'].values())
            if 'hertz_equivalent_pressure_kPa' in eq:
                txt += ' (a Hertz contact this stiff at ~%d kPa)' % eq['hertz_equivalent_pressure_kPa']
            cells.append(txt)
        model = {'none': 'hertz tangential history', 'rolling_resistance': '+ rolling_friction epsd2',
                 'cohesion': '+ cohesion sjkr', 'end_restraint': 'platens (type 3) friction, H/D 1',
                 'linear_contact': 'hooke tangential history',
                 'lateral_friction': 'lateral walls (type 2) friction in shear, platens smooth',
                 'soft_fines': 'spheres below a diameter softer (type 4)'}[effect(case)]
        print('| %s | %s | %s | %s | %s |' % (case, model, probe, cells[0], cells[1]))


def main(argv):
    if len(argv) < 2:
        sys.exit(__doc__)
    cmd, a = argv[1], argv[2:]
    if cmd == 'cases':
        print('\n'.join(CASES))
    elif cmd == 'count':
        print(count(a[0], float(a[1])))
    elif cmd == 'hd':
        print('%g' % CASES[a[0]]['hd'])
    elif cmd == 'types':
        print(atom_types(a[0]))
    elif cmd == 'loose':
        loose(int(a[0]), float(a[1]), int(a[2]), a[3])
    elif cmd == 'prep-steps':
        # The walls travel about 0.2 of their sides to the consolidated
        # packing, the x+ wall at VMAX (the others as fast in strain), then
        # 20,000 steps for the servos to settle (a 300-sphere smoke run was
        # within 0.1 % of sigma3 9,000 steps after the walls stopped);
        # 0.25 for a margin.
        walls = peers.read_packing(a[0])[0]
        print(int(math.ceil(0.25 * (walls[1] - walls[0]) / (float(a[2]) * float(a[1])))) + 20000)
    elif cmd == 'model':
        model(a[0], a[1], a[2])
    elif cmd == 'packing':
        packing(a[0], a[1], a[2], float(a[3]) if len(a) > 3 else None)
    elif cmd == 'record':
        record(a[0], a[1], float(a[2]), float(a[3]), int(a[4]), int(a[5]))
    elif cmd == 'table':
        table()
    elif cmd == 'truth':
        truth(a[0], a[1], json.loads(a[2]), json.loads(a[3]))
    else:
        sys.exit('foreign.py: unknown command %s\n%s' % (cmd, __doc__))
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv))
