#!/usr/bin/env python3
"""Writes examples/weather/dayflux-synthetic.epw: a SYNTHETIC year of hourly weather for a
made-up site, for testing the EPW reader and the annual metrics. It is not measured data and
must not be used for design.

Model (plausible, not accurate):
  * sun: Spencer (1971) declination and equation of time, evaluated at six points in each hour
    (the EPW record labelled hour h covers h-1 .. h local standard time) and averaged;
  * clear sky: ASHRAE monthly A, B, C model, DNI = A exp(-B / sin(altitude)), diffuse
    horizontal = C DNI;
  * clouds: cover c in 0..1 from a seeded 64-bit linear congruential generator (integer
    arithmetic, so the draws are the same on every platform and Python version), persistent
    from day to day and cloudier in winter; global horizontal = clear (1 - 0.75 c^3.4) (Kasten & Czeplak 1980) and
    the diffuse fraction rises from its clear-sky value to 1 as c^2;
  * illuminance from constant luminous efficacies (diffuse 120 lm/W, direct 100 lm/W);
  * temperatures, humidity, wind: simple seasonal and daily cycles plus noise.

Run from anywhere: python3 scripts/make_sample_epw.py
"""
import math
import os

LAT, LON, TZ, ELEV = 45.0, 7.5, 1.0, 200.0  # a made-up place; standard meridian 15 E
YEAR = 2021  # not a leap year; 1 January 2021 was a Friday
DAYS = [31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31]
# ASHRAE clear-sky constants per month: A (W/m2), B (per air mass), C (diffuse ratio).
ASHRAE = [(1230, 0.142, 0.058), (1215, 0.144, 0.060), (1186, 0.156, 0.071),
          (1136, 0.180, 0.097), (1104, 0.196, 0.121), (1088, 0.205, 0.134),
          (1085, 0.207, 0.136), (1107, 0.201, 0.122), (1151, 0.177, 0.092),
          (1192, 0.160, 0.073), (1221, 0.149, 0.063), (1233, 0.142, 0.057)]
K_DIFFUSE, K_DIRECT = 120.0, 100.0  # lm/W
SUBSTEPS = 6


class Lcg:
    """Knuth's MMIX LCG; integer state, so every platform draws the same numbers."""

    def __init__(self, seed):
        self.state = seed

    def uniform(self):
        self.state = (6364136223846793005 * self.state + 1442695040888963407) % (1 << 64)
        return (self.state >> 11) / float(1 << 53)


def clamp(x, lo=0.0, hi=1.0):
    return max(lo, min(hi, x))


def tenth(x):
    """One decimal, without the '-0.0' that plain formatting gives for small negatives."""
    text = "%.1f" % x
    return "0.0" if text == "-0.0" else text


def sin_altitude(doy, lst_hour):
    """Sine of the solar altitude at a local standard time (hours) of day-of-year doy."""
    g = 2 * math.pi * (doy - 1) / 365.0
    decl = (0.006918 - 0.399912 * math.cos(g) + 0.070257 * math.sin(g)
            - 0.006758 * math.cos(2 * g) + 0.000907 * math.sin(2 * g)
            - 0.002697 * math.cos(3 * g) + 0.00148 * math.sin(3 * g))
    eot = 229.18 * (0.000075 + 0.001868 * math.cos(g) - 0.032077 * math.sin(g)
                    - 0.014615 * math.cos(2 * g) - 0.040849 * math.sin(2 * g))  # minutes
    solar_time = lst_hour + (4 * (LON - 15 * TZ) + eot) / 60.0
    omega = math.radians(15 * (solar_time - 12))
    lat = math.radians(LAT)
    return math.sin(lat) * math.sin(decl) + math.cos(lat) * math.cos(decl) * math.cos(omega)


def hour_radiation(doy, month, hour, cloud):
    """Hour-mean radiation (W/m2 = Wh/m2 over the hour) and illuminance (lx) for the interval
    hour-1 .. hour, plus the extraterrestrial values."""
    a, b, c = ASHRAE[month - 1]
    i0 = 1367 * (1 + 0.033 * math.cos(2 * math.pi * doy / 365.0))
    sums = [0.0] * 7  # etr_h, ghi, dni, dhi, ghi_lx, dni_lx, dhi_lx
    sun_seen = False
    for k in range(SUBSTEPS):
        s = sin_altitude(doy, hour - 1 + (k + 0.5) / SUBSTEPS)
        if s <= 0.01:  # below ~0.6 deg the clear-sky formula gives next to nothing
            continue
        sun_seen = True
        dni_clear = a * math.exp(-b / s)
        ghi_clear = dni_clear * (s + c)
        ghi = ghi_clear * (1 - 0.75 * cloud ** 3.4)
        f_clear = c / (s + c)
        dhi = ghi * (f_clear + (1 - f_clear) * cloud ** 2)
        dni = (ghi - dhi) / s
        for i, v in enumerate((i0 * s, ghi, dni, dhi, K_DIRECT * dni * s + K_DIFFUSE * dhi,
                               K_DIRECT * dni, K_DIFFUSE * dhi)):
            sums[i] += v
    means = [v / SUBSTEPS for v in sums]
    return means, (i0 if sun_seen else 0.0)


def records():
    rng = Lcg(20240601)
    daily = 0.5
    cloud = 0.5
    doy = 0
    for month in range(1, 13):
        for day in range(1, DAYS[month - 1] + 1):
            doy += 1
            # Day-to-day persistence with a winter-cloudier seasonal mean.
            mean = 0.65 + 0.15 * math.cos(2 * math.pi * (doy - 15) / 365.0)
            daily = clamp(0.55 * daily + 0.45 * (mean + 1.4 * (rng.uniform() - 0.5)))
            for hour in range(1, 25):
                cloud = clamp(0.5 * cloud + 0.5 * (daily + 0.3 * (rng.uniform() - 0.5)))
                (etr_h, ghi, dni, dhi, ghi_lx, dni_lx, dhi_lx), etr_n = \
                    hour_radiation(doy, month, hour, cloud)
                t_mid = hour - 0.5
                seasonal = 12 + 10 * math.sin(2 * math.pi * (doy - 105) / 365.0)
                diurnal = 5 * (1 - 0.6 * cloud) * math.cos(2 * math.pi * (t_mid - 15) / 24)
                dry = seasonal + diurnal + 1.5 * (rng.uniform() - 0.5)
                dew = dry - (1.5 + 7 * (1 - cloud)) - max(diurnal, 0)
                rh = 100 * math.exp(17.625 * dew / (243.04 + dew) - 17.625 * dry / (243.04 + dry))
                tenths = round(10 * cloud)
                # Sky emissivity as EnergyPlus estimates it from dew point and sky cover.
                eps = (0.787 + 0.764 * math.log((dew + 273.15) / 273.0)) * (
                    1 + 0.0224 * tenths - 0.0035 * tenths ** 2 + 0.00028 * tenths ** 3)
                ir = eps * 5.6697e-8 * (dry + 273.15) ** 4
                pressure = 101325 * (1 - 2.25577e-5 * ELEV) ** 5.25588
                wind_dir = 10 * int(36 * rng.uniform())
                wind_speed = 1 + 5 * rng.uniform()
                precip_water = 10 * math.exp(0.07 * dew - 0.075)  # mm, Radiance/Perez estimate
                fields = [YEAR, month, day, hour, 0,
                          "?9?9?9?9E0?9?9?9?9?9?9?9?9?9?9?9?9?9?9?9*9*9?9?9?9",
                          tenth(dry), tenth(dew), "%d" % round(rh), "%d" % round(pressure),
                          "%d" % round(etr_h), "%d" % round(etr_n), "%d" % round(ir),
                          "%d" % round(ghi), "%d" % round(dni), "%d" % round(dhi),
                          "%d" % round(ghi_lx), "%d" % round(dni_lx), "%d" % round(dhi_lx),
                          9999,  # zenith luminance: missing-value code, not modelled
                          wind_dir, tenth(wind_speed), tenths, round(0.7 * tenths),
                          9999, 99999, 9, 999999999,  # visibility, ceiling, weather: missing
                          "%.0f" % precip_water, "0.100", 0, 88, "0.200", 0, 1]
                assert len(fields) == 35
                yield ",".join(str(f) for f in fields)


def header():
    return [
        "LOCATION,Dayflux Synthetic Site,-,ZZZ,SYNTHETIC (dayflux),000000,%.2f,%.2f,%.1f,%.1f"
        % (LAT, LON, TZ, ELEV),
        "DESIGN CONDITIONS,0",
        "TYPICAL/EXTREME PERIODS,0",
        "GROUND TEMPERATURES,0",
        "HOLIDAYS/DAYLIGHT SAVINGS,No,0,0,0",
        "COMMENTS 1,SYNTHETIC WEATHER FOR TESTING ONLY - NOT MEASURED DATA - DO NOT USE FOR "
        "DESIGN. Made-up site. Clear-sky radiation (ASHRAE monthly A/B/C model) reduced by "
        "deterministic pseudo-random cloud cover (Kasten-Czeplak).",
        "COMMENTS 2,Generated by dayflux scripts/make_sample_epw.py; illuminance from constant "
        "efficacies (diffuse 120 lm/W; direct 100 lm/W); zenith luminance missing.",
        "DATA PERIODS,1,1,Data,Friday, 1/ 1,12/31",
    ]


def main():
    out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "examples", "weather",
                       "dayflux-synthetic.epw")
    os.makedirs(os.path.dirname(out), exist_ok=True)
    lines = header() + list(records())
    assert len(lines) == 8 + 8760
    with open(out, "w", newline="\n") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
