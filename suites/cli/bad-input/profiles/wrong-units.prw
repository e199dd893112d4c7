! Bad input (issue 18 bad-input matrix): units.len names a unit the reader does not know (inches).
! Otherwise a 12-point arc z = y^2/600 mm in SIMPACK profile format.
  header.begin
    version = 1
    type = 0
  header.end
  spline.begin
    units.len = 'inch'
    units.len.f = +3.937e+01
    point.begin
      -30.0000 1.5000
      -24.5455 1.0041
      -19.0909 0.6074
      -13.6364 0.3099
      -8.1818 0.1116
      -2.7273 0.0124
      2.7273 0.0124
      8.1818 0.1116
      13.6364 0.3099
      19.0909 0.6074
      24.5455 1.0041
      30.0000 1.5000
    point.end
  spline.end
