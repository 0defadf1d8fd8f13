#pragma once
// Solar position by the NREL Solar Position Algorithm (Reda and Andreas 2004, NREL/TP-560-34302),
// accurate to +-0.0003 deg for years -2000..6000. See docs/validation.md, Solar position.
namespace dayflux::sky {

struct SpaInput {
  int year = 2000, month = 1, day = 1;
  int hour = 12, minute = 0;
  double second = 0;
  double timezone = 0;         // hours east of UTC of the local *standard* time given (-7 = MST)
  double latitude = 0;         // degrees, north positive
  double longitude = 0;        // degrees, east positive
  double elevation = 0;        // metres
  double pressure = 1013.25;   // mbar
  double temperature = 12;     // deg C
  double delta_t = 69.184;     // TT - UT seconds; see estimateDeltaT
  double atmos_refract = 0.5667;  // deg, refraction at sunrise/sunset
  double slope = 0;            // surface slope from horizontal, deg (for incidence)
  double azm_rotation = 0;     // surface azimuth rotation from south, east negative, deg
};

struct SpaResult {
  // Intermediate values, exposed so the tests can follow the SPA report step by step.
  double jd = 0, jde = 0, jc = 0, jce = 0, jme = 0;
  double l = 0, b = 0, r = 0;            // heliocentric longitude, latitude (deg), radius (AU)
  double del_psi = 0, del_epsilon = 0;   // nutation (deg)
  double epsilon = 0;                    // true obliquity (deg)
  double lambda = 0;                     // apparent sun longitude (deg)
  double nu = 0;                         // apparent sidereal time at Greenwich (deg)
  double alpha = 0, delta = 0;           // geocentric right ascension, declination (deg)
  double h = 0;                          // observer local hour angle (deg)
  double delta_prime = 0, h_prime = 0;   // topocentric declination, local hour angle (deg)
  double e0 = 0;                         // topocentric elevation without refraction (deg)
  double e = 0;                          // apparent (refracted) elevation (deg)
  double zenith = 0;                     // topocentric zenith = 90 - e (deg)
  double azimuth_astro = 0;              // from south, westward (deg)
  double azimuth = 0;                    // compass bearing from north, eastward (deg)
  double incidence = 0;                  // on the surface given by slope / azm_rotation (deg)
  double eot = 0;                        // equation of time (minutes)

  // Further steps of the report's worked example (Reda and Andreas 2004), kept last so that the
  // layout above is unchanged.
  double theta = 0, beta = 0;            // geocentric longitude, latitude (deg)
  double x0 = 0, x1 = 0, x2 = 0, x3 = 0, x4 = 0;  // nutation arguments (deg)
  double epsilon0 = 0;                   // mean obliquity (arc seconds)
  double del_tau = 0;                    // aberration correction (deg)
  double nu0 = 0;                        // mean sidereal time at Greenwich (deg)
  double xi = 0;                         // equatorial horizontal parallax (deg)
  double del_alpha = 0;                  // parallax in right ascension (deg)
  double alpha_prime = 0;                // topocentric right ascension (deg)
  double del_e = 0;                      // refraction correction (deg), 0 when not applied
  double zenith0 = 0;                    // topocentric zenith without refraction = 90 - e0 (deg)
};

SpaResult computeSpa(const SpaInput& in);

// TT - UT in seconds for a calendar year and month (Espenak and Meeus polynomials, as pvlib's
// fallback); used when the user gives no delta T.
double estimateDeltaT(int year, int month);

// Day of the year 1..366 of a Gregorian date.
int dayOfYear(int year, int month, int day);

}  // namespace dayflux::sky
