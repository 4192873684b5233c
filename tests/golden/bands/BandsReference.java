// Writes DAIDALUS's instantaneous direction and vertical-speed bands of .daa encounters as JSON,
// the reference data of tests/plan/bands/test_bands_daidalus.py (see README.md beside it).
//
// Usage: java -cp DAIDALUS2.jar:. BandsReference CONF STRIDE_S FILE.daa... > daidalus_bands.json
//
// Every time step whose time is a multiple of STRIDE_S is evaluated by a new Daidalus object
// loaded from CONF, so no hysteresis can carry over from one step to the next. For each step it
// writes the ownship's and the intruders' states in DAIDALUS's local Euclidean frame (its ENU
// projection at the ownship, SI: m and m/s; in wind, the velocities are air velocities), the
// time interval of violation of the corrective volume with each intruder [s], and every band
// interval with its region: directions in degrees clockwise from north, vertical speeds in fpm.

import gov.nasa.larcfm.ACCoRD.BandsRegion;
import gov.nasa.larcfm.ACCoRD.ConflictData;
import gov.nasa.larcfm.ACCoRD.Daidalus;
import gov.nasa.larcfm.ACCoRD.DaidalusFileWalker;
import gov.nasa.larcfm.ACCoRD.TrafficState;
import gov.nasa.larcfm.Util.Interval;
import gov.nasa.larcfm.Util.Vect3;
import java.io.File;
import java.util.ArrayList;
import java.util.List;

public class BandsReference {

    private static String num(double x) {
        if (Double.isNaN(x) || Double.isInfinite(x)) {
            return "null";
        }
        return Double.toString(x);
    }

    private static String vec(Vect3 v) {
        return "[" + num(v.x) + ", " + num(v.y) + ", " + num(v.z) + "]";
    }

    private static String quoted(String s) {
        return "\"" + s.replace("\\", "\\\\").replace("\"", "\\\"") + "\"";
    }

    private static String step(Daidalus daa) {
        TrafficState own = daa.getOwnshipState();
        StringBuilder b = new StringBuilder();
        b.append("{\"t_s\": ").append(num(daa.getCurrentTime()));
        b.append(", \"own\": {\"id\": ").append(quoted(own.getId()));
        b.append(", \"s_m\": ").append(vec(own.get_s()));
        b.append(", \"v_mps\": ").append(vec(own.get_v())).append("}");
        b.append(", \"wind_to_mps\": ").append(vec(daa.getWindVelocityTo().vect3()));
        b.append(", \"traffic\": [");
        for (int ac = 1; ac <= daa.lastTrafficIndex(); ++ac) {
            TrafficState intruder = daa.getAircraftStateAt(ac);
            ConflictData loss = daa.violationOfCorrectiveThresholds(ac);
            if (ac > 1) {
                b.append(", ");
            }
            b.append("{\"id\": ").append(quoted(intruder.getId()));
            b.append(", \"s_m\": ").append(vec(intruder.get_s()));
            b.append(", \"v_mps\": ").append(vec(intruder.get_v()));
            b.append(", \"loss_s\": ");
            if (loss.conflict()) {
                b.append("[").append(num(loss.getTimeIn())).append(", ")
                        .append(num(loss.getTimeOut())).append("]");
            } else {
                b.append("null");
            }
            b.append("}");
        }
        b.append("], \"direction_deg\": [");
        for (int i = 0; i < daa.horizontalDirectionBandsLength(); ++i) {
            Interval ii = daa.horizontalDirectionIntervalAt(i, "deg");
            BandsRegion region = daa.horizontalDirectionRegionAt(i);
            b.append(i > 0 ? ", " : "").append("[").append(num(ii.low)).append(", ")
                    .append(num(ii.up)).append(", ").append(quoted(region.toString())).append("]");
        }
        b.append("], \"vertical_speed_fpm\": [");
        for (int i = 0; i < daa.verticalSpeedBandsLength(); ++i) {
            Interval ii = daa.verticalSpeedIntervalAt(i, "fpm");
            BandsRegion region = daa.verticalSpeedRegionAt(i);
            b.append(i > 0 ? ", " : "").append("[").append(num(ii.low)).append(", ")
                    .append(num(ii.up)).append(", ").append(quoted(region.toString())).append("]");
        }
        b.append("]}");
        return b.toString();
    }

    public static void main(String[] args) {
        if (args.length < 3) {
            System.err.println("usage: BandsReference CONF STRIDE_S FILE.daa...");
            System.exit(2);
        }
        String conf = args[0];
        double stride = Double.parseDouble(args[1]);
        List<String> encounters = new ArrayList<String>();
        for (int k = 2; k < args.length; ++k) {
            String path = args[k];
            DaidalusFileWalker walker = new DaidalusFileWalker(path);
            List<String> steps = new ArrayList<String>();
            while (!walker.atEnd()) {
                double t = walker.getTime();
                Daidalus daa = new Daidalus();
                if (!daa.loadFromFile(conf)) {
                    System.err.println("cannot load " + conf);
                    System.exit(1);
                }
                walker.readState(daa);
                double r = t / stride;
                if (Math.abs(r - Math.rint(r)) > 1e-9) {
                    continue;
                }
                steps.add(step(daa));
            }
            encounters.add("{\"file\": " + quoted(new File(path).getName()) + ", \"steps\": [\n  "
                    + String.join(",\n  ", steps) + "\n]}");
        }
        System.out.println("{\"encounters\": [\n" + String.join(",\n", encounters) + "\n]}");
    }
}
