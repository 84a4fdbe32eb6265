# The path the robot ran in one time step, by explore's rule: from each
# sub-step's pathline (the files, in sub-step order) the poses up to that
# sub-step's end time (ends: comma-separated, one per file), each at least
# 1e-6 s later than the last pose kept; when the last pose kept is earlier
# than the step's end (end), the robot waits there until then. Comment
# lines are dropped; pose lines are copied unchanged.
BEGIN { split(ends, e, ","); k = 0; have = 0 }
FNR == 1 { k++ }
/^#/ || NF == 0 { next }
{
  t = $1 + 0
  if (t > e[k] + 1e-9) next
  if (have && t < last + 1e-6) next
  print
  last = t
  have = 1
  line = $0
}
END {
  if (have && last < end - 1e-6) {
    sub(/^[^ ]+/, sprintf("%.9f", end), line)
    print line
  }
}
