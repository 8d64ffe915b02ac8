"""Reference data for tests/toolbox_codes.rs: the usual Python robotics toolbox's analytic
inverse kinematics of its DH PUMA 560 (`roboticstoolbox.models.DH.Puma560`, the classic
parameter set knotpath's `Puma560Dh::classic()` carries), for each three-letter configuration
code, at a few poses given by joint vectors.

Run once (needs `pip install roboticstoolbox-python`):
    python3 toolbox_configurations.py > toolbox_configurations.txt
Each line: the eight toolbox solutions' code and joints for one pose, after the pose's own
joint vector; angles in rad, printed with 17 significant digits.
"""

import numpy as np
import roboticstoolbox as rtb

puma = rtb.models.DH.Puma560()
poses = [
    [0.3, 0.9, -2.1, 0.4, 0.7, -0.2],
    [-1.2, 0.4, 0.5, -0.8, 1.1, 2.0],
    [2.0, -0.6, -0.3, 1.4, -0.9, 0.3],
    [0.1, 1.3, -1.0, -2.2, 0.4, -1.7],
]
codes = ["luf", "lun", "ldf", "ldn", "ruf", "run", "rdf", "rdn"]
for q in poses:
    T = puma.fkine(q)
    fields = ["pose"] + [f"{v:.17g}" for v in q]
    for code in codes:
        sol = puma.ikine_a(T, config=code)
        if not sol.success:
            fields += [code, "none"]
            continue
        fields += [code] + [f"{v:.17g}" for v in np.asarray(sol.q)]
    print(" ".join(fields))
