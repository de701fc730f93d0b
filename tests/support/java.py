"""The ``java`` command of the tests' JVM runs of a few seconds each (Maestro, VDMJ, xsd2vdm).

A JVM that lives for seconds spends much of its CPU time on the optimizing JIT compiler (C2)
and on the parallel collector's threads, work that pays off only in long runs. With the first
compiler alone and the serial collector, Maestro's 9 s run of the Section 5 loop takes half the
CPU time (4.7 user-seconds to 2.3 on this project's 2-core machine); the programs compute the
same.
"""

JAVA = ("java", "-XX:TieredStopAtLevel=1", "-XX:+UseSerialGC")
