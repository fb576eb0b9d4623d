"""FLOW heterogeneous bottleneck (spec section 7), all vehicles SUMO-IDM humans.

usage: /usr/bin/python3 bottleneck.py build            -> writes net/routes/cfgs for F=2300,2500
       /usr/bin/python3 bottleneck.py run F SEED       -> prints one JSON line
"""
import json
import os
import sys
import time

import common

D = os.path.join(common.HERE, "bottleneck")
DT = 0.5
WARMUP, HORIZON = 40, 1000

TYPES = [  # id, length, share of HV inflow
    ("passenger", 5.0, 0.70), ("semitruck", 21.9, 0.10), ("motorcycle", 1.5, 0.10),
    ("delivery", 8.0, 0.05), ("public_bus", 12.2, 0.05)]


def build():
    nodes = [
        {"id": "1", "x": 0, "y": 0}, {"id": "2", "x": 100, "y": 0}, {"id": "3", "x": 410, "y": 0},
        {"id": "4", "x": 550, "y": 0, "type": "zipper", "radius": 20},
        {"id": "5", "x": 830, "y": 0, "type": "zipper", "radius": 20},
        {"id": "6", "x": 985, "y": 0},
        {"id": "fake1", "x": 0, "y": 1}, {"id": "fake2", "x": 0, "y": 2}]
    spec = [("1", "1", "2", 100, 4), ("2", "2", "3", 310, 4), ("3", "3", "4", 140, 4),
            ("4", "4", "5", 280, 2), ("5", "5", "6", 155, 1)]
    edges = [{"id": i, "from": a, "to": b, "length": L, "numLanes": n, "speed": 23,
              "spreadType": "center"} for i, a, b, L, n in spec]
    edges.append({"id": "fake_edge", "from": "fake1", "to": "fake2", "length": 1, "numLanes": 1, "speed": 23})
    conns = []
    for i in range(4):
        conns.append({"from": "1", "to": "2", "fromLane": i, "toLane": i})
        conns.append({"from": "2", "to": "3", "fromLane": i, "toLane": i})
        conns.append({"from": "3", "to": "4", "fromLane": i, "toLane": i // 2})
    for i in range(2):
        conns.append({"from": "4", "to": "5", "fromLane": i, "toLane": 0})
    net = common.build_net(D, "bottleneck", nodes, edges, conns)
    routes = {"route1_0": ["1", "2", "3", "4", "5"], "route2_0": ["2", "3", "4", "5"],
              "route3_0": ["3", "4", "5"], "route4_0": ["4", "5"], "route5_0": ["5"]}
    for F in (2300, 2500):
        vtypes = [common.idm_vtype(t, length=L) for t, L, _ in TYPES]
        flows = []
        for k, (t, _, share) in enumerate(TYPES):
            flows.append({"id": "flow_%d0" % k, "type": t, "route": "route1_0", "vehsPerHour": share * 0.9 * F,
                          "departLane": "random", "departSpeed": 10, "begin": 1, "end": 86400})
        # RV flow kept as a flow but with the human passenger vType
        flows.append({"id": "flow_%d0" % len(TYPES), "type": "passenger", "route": "route1_0",
                      "vehsPerHour": 0.1 * F, "departLane": "random", "departSpeed": 10, "begin": 1, "end": 86400})
        rou = os.path.join(D, "bottleneck_%d.rou.xml" % F)
        common.write_routes(rou, vtypes, routes, flows)
        common.write_sumocfg(os.path.join(D, "bottleneck_%d.sumocfg" % F), net, rou)
        # variant for timing the plain sumo binary: same, lane changing disabled through LC2013 params,
        # end time = (1 + 1040) steps
        vt2 = [dict(v, lcStrategic=-1, lcCooperative=0, lcSpeedGain=0, lcKeepRight=0) for v in vtypes]
        rou2 = os.path.join(D, "bottleneck_%d_plain.rou.xml" % F)
        common.write_routes(rou2, vt2, routes, flows)
        common.write_sumocfg(os.path.join(D, "bottleneck_%d_plain.sumocfg" % F), net, rou2,
                             end=(1 + WARMUP + HORIZON) * DT)
    print(net)


def run(F, seed):
    import libsumo as ts
    cfg = os.path.join(D, "bottleneck_%d.sumocfg" % F)
    ts.start(common.flow_sumo_args(cfg, DT, seed, no_warnings=True))
    # 6 initial vehicles, one per type (incl. the RV, here a passenger), FLOW 'uniform' placement (approx.)
    init = [("passenger", "2", 0, 5.0), ("semitruck", "2", 1, 5.0), ("motorcycle", "2", 2, 5.0),
            ("delivery", "2", 3, 5.0), ("public_bus", "4", 0, 96.0), ("passenger", "4", 1, 96.0)]
    for k, (t, e, lane, pos) in enumerate(init):
        ts.vehicle.add("init_%d" % k, "route%s_0" % e, typeID=t, departLane=str(lane),
                       departPos=str(pos), departSpeed="0")

    def after_step():
        for v in ts.simulation.getDepartedIDList():
            ts.vehicle.setSpeedMode(v, 9)
            ts.vehicle.setLaneChangeMode(v, 0)
        ids = ts.vehicle.getIDList()
        sp = [ts.vehicle.getSpeed(v) for v in ids]
        dep[0] += ts.simulation.getDepartedNumber()
        return ts.simulation.getArrivedNumber(), (sum(sp) / len(sp) if sp else None), len(ids)

    dep = [0]
    ts.simulationStep()  # FLOW reset step
    after_step()
    arrived, speeds, nveh = [], [], []
    t_step = 0.0
    t0 = time.perf_counter()
    for s in range(WARMUP + HORIZON):
        a = time.perf_counter()
        ts.simulationStep()
        t_step += time.perf_counter() - a
        n, m, nv = after_step()
        arrived.append(n)
        speeds.append(m)
        nveh.append(nv)
    t_total = time.perf_counter() - t0
    pending = len(ts.simulation.getPendingVehicles())
    ts.close()
    last = arrived[-HORIZON:]
    ms = [m for m in speeds[-HORIZON:] if m is not None]
    return {"scenario": "bottleneck", "F": F, "seed": seed,
            "outflow_vph": sum(last) * 3600.0 / (HORIZON * DT),
            "arrived_last1000": sum(last),
            "mean_speed_last1000": sum(ms) / len(ms),
            "mean_speed_all1040": sum(m for m in speeds if m is not None) / len([m for m in speeds if m is not None]),
            "departed_total": dep[0], "pending_insert_end": pending,
            "veh_in_net_end": nveh[-1], "mean_veh_in_net_last1000": sum(nveh[-HORIZON:]) / HORIZON,
            "wall_simStep_s": t_step, "wall_loop_s": t_total,
            "steps_per_s_simStep": (WARMUP + HORIZON) / t_step,
            "steps_per_s_loop": (WARMUP + HORIZON) / t_total}


if __name__ == "__main__":
    if sys.argv[1] == "build":
        build()
    else:
        print(json.dumps(run(int(sys.argv[2]), int(sys.argv[3]))))
