import aerocosim.actuator_cmd_t;
import aerocosim.reference_t;
import aerocosim.sensor_attitude_t;
import aerocosim.sensor_joint_t;
import aerocosim.sensor_position_t;
import aerocosim.tick_t;
import java.io.IOException;
import java.util.List;
import lcm.lcm.LCM;

/**
 * A controller process in Java that takes aerocosim-controller's place (docs/messages.md):
 *
 *   aerocosim run rc_hover --realtime --netns --controller-cmd \
 *     'java -cp build/share/aerocosim/aerocosim_examples.jar:build/share/aerocosim/aerocosim_types.jar:/usr/share/java/lcm.jar HoverController'
 *
 * It reads SENSOR_POSITION (30 Hz), SENSOR_ATTITUDE and SENSOR_JOINT (500 Hz), and at each of its
 * ticks (the plant's TICK, every plant_hz / controller_hz ticks) publishes ACTUATOR_CMD (HoverLaw on
 * the newest samples) and REFERENCE (its set-point, so `aerocosim analyze` gives the tracking
 * error). `aerocosim run` tells it the bus, the run and the rates by environment variables.
 *
 * Options: --x X --z Z --theta12 T (the set-point, default 0, -1, 0: where the RC scenarios start);
 * --skip-one-in N (send no command at one tick in N: the plant holds the last one and counts a
 * deadline miss; for tests). Prints what it did on stderr at the end.
 */
public final class HoverController implements AerocosimParticipant.Component {
  private final HoverLaw law;
  private final long skipOneIn;
  private final double stepS;
  private AerocosimParticipant bus;
  private sensor_position_t position;
  private sensor_attitude_t attitude;
  private sensor_joint_t joint;
  private long lastActTick = -1, commands = 0, skipped = 0, ticks = 0;

  HoverController(HoverLaw law, long skipOneIn, double stepS) {
    this.law = law;
    this.skipOneIn = skipOneIn;
    this.stepS = stepS;
  }

  @Override
  public void onMessage(String channel, byte[] data, long seq) throws IOException {
    switch (channel) {
      case "SENSOR_POSITION": position = new sensor_position_t(data); break;
      case "SENSOR_ATTITUDE": attitude = new sensor_attitude_t(data); break;
      case "SENSOR_JOINT": joint = new sensor_joint_t(data); break;
      default: break;
    }
  }

  @Override
  public void onTick(tick_t tick) throws IOException {
    ++ticks;
    if (position == null || attitude == null || joint == null) return;  // nothing measured yet: the plant holds
    final long k = tick.header.tick;
    final double dt = lastActTick < 0 ? 0.0 : (k - lastActTick) * stepS;
    lastActTick = k;
    final double[] u = law.inputs(position.p, position.v, attitude.theta1, attitude.theta1_dot, joint.theta2,
                                  joint.theta2_dot, dt);
    if (skipOneIn > 0 && ticks % skipOneIn == 0 && tick.final_tick == 0) {
      ++skipped;  // this tick's command is never sent
    } else {
      actuator_cmd_t cmd = new actuator_cmd_t();
      cmd.header = bus.stamp("ACTUATOR_CMD", k, tick.header.sim_time_ns);
      cmd.nu = 3;
      cmd.u = u;
      bus.publish("ACTUATOR_CMD", cmd, cmd.header.seq);
      ++commands;
    }
    reference_t ref = new reference_t();
    ref.header = bus.stamp("REFERENCE", k, tick.header.sim_time_ns);
    ref.center_of_mass = 0;  // y is P_M
    ref.y = new double[] {law.xRef, law.zRef, law.theta12Ref};
    ref.y_d1 = new double[3];
    ref.y_d2 = new double[3];
    ref.y_d3 = new double[3];
    ref.y_d4 = new double[3];
    bus.publish("REFERENCE", ref, ref.header.seq);
  }

  static String env(String key) {
    String v = System.getenv(key);
    if (v == null || v.isEmpty()) {
      System.err.println("HoverController: " + key + " is not set (start it with aerocosim run ... --controller-cmd)");
      System.exit(2);
    }
    return v;
  }

  public static void main(String[] args) throws Exception {
    double x = 0.0, z = -1.0, theta12 = 0.0;
    long skipOneIn = 0;
    for (int i = 0; i < args.length; ++i) {
      final String a = args[i];
      if (a.equals("--help") || a.equals("-h")) {
        System.out.println("HoverController [--x X] [--z Z] [--theta12 T] [--skip-one-in N]\n"
            + "  a PVTOL (case RC) hover controller over aerocosim's messages (docs/messages.md), started by\n"
            + "  aerocosim run SCENARIO [--realtime] --controller-cmd 'java -cp JARS HoverController ...';\n"
            + "  set-point P_M = (X, Z) [m], theta12 = T [rad] (default 0, -1, 0); --skip-one-in N: no command\n"
            + "  at one tick in N (the plant holds the last one and counts a deadline miss)");
        return;
      }
      if (i + 1 >= args.length) {
        System.err.println("HoverController: " + a + " needs a value (--help)");
        System.exit(2);
      }
      final String v = args[++i];
      try {
        switch (a) {
          case "--x": x = Double.parseDouble(v); break;
          case "--z": z = Double.parseDouble(v); break;
          case "--theta12": theta12 = Double.parseDouble(v); break;
          case "--skip-one-in": skipOneIn = Long.parseLong(v); break;
          default:
            System.err.println("HoverController: unknown option " + a + " (--help)");
            System.exit(2);
        }
      } catch (NumberFormatException e) {
        System.err.println("HoverController: " + a + " " + v + " is not a number");
        System.exit(2);
      }
    }
    final double plantHz = Double.parseDouble(env("AEROCOSIM_PLANT_HZ"));
    final double controllerHz = Double.parseDouble(env("AEROCOSIM_CONTROLLER_HZ"));
    final long period = Math.max(1, Math.round(plantHz / controllerHz));
    final boolean lockstep = env("AEROCOSIM_MODE").equals("lockstep");
    HoverController controller = new HoverController(new HoverLaw(x, z, theta12), skipOneIn, 1.0 / plantHz);
    LCM lcm = new LCM(env("AEROCOSIM_LCM_URL"));
    controller.bus = new AerocosimParticipant(lcm, "controller", Long.parseLong(env("AEROCOSIM_RUN_ID")), lockstep,
        period, List.of("SENSOR_POSITION", "SENSOR_ATTITUDE", "SENSOR_JOINT"), controller);
    controller.bus.sayHelloUntilStarted();
    controller.bus.waitForTheEnd();
    synchronized (controller.bus) {
      System.err.println("HoverController: " + controller.commands + " commands sent, " + controller.skipped
          + " skipped (--skip-one-in), " + (lockstep ? "lockstep" : "real time"));
    }
    lcm.close();
  }
}
