package mrslam.spyprobe;

import java.awt.Component;
import java.awt.Container;
import java.awt.Rectangle;
import java.awt.Robot;
import java.awt.Window;
import java.awt.event.InputEvent;
import java.awt.event.MouseEvent;
import java.awt.image.BufferedImage;
import java.io.File;
import java.util.Collections;
import java.util.HashMap;
import java.util.Map;
import java.util.concurrent.atomic.AtomicReference;
import javax.imageio.ImageIO;
import javax.swing.JMenuItem;
import javax.swing.JPopupMenu;
import javax.swing.JTable;
import javax.swing.MenuElement;
import javax.swing.MenuSelectionManager;
import javax.swing.SwingUtilities;
import javax.swing.table.TableModel;
import mrslam.spy.GridPanel;

/**
 * A Java agent for the lcm-spy test (JAVA_TOOL_OPTIONS=-javaagent:spy_probe.jar=ARGS, so the
 * real `mrslam spy` command line is what runs). It waits until lcm-spy's channel table lists
 * the expected channels with mrslam types, takes a screenshot, opens the map plugin on a grid
 * channel, waits for a drawn map, takes a second screenshot, and exits 0 (1 on a failure).
 * ARGS: SCREENSHOT.png;CHANNEL=TYPE,CHANNEL=TYPE,...;GRID_CHANNEL;GRID_SCREENSHOT.png[;GRIDS]
 * (GRIDS: how many maps the plugin must have drawn, default 2).
 */
public final class SpyProbe {
  // Generous: lcm-spy and the run share 2 cores with the rest of the test suite.
  private static final long GIVE_UP_MS = 400_000;
  private static final long POLL_MS = 500;

  private SpyProbe() {}

  public static void premain(String args) {
    Thread probe = new Thread(() -> run(args.split(";")), "spy-probe");
    probe.setDaemon(true);
    probe.start();
  }

  private static void run(String[] args) {
    try {
      String[] channels = args[1].split(",");
      JTable table = waitForChannels(channels);
      saveChecked(capture(windowBounds(table)), args[0]);
      int grids = args.length > 4 ? Integer.parseInt(args[4]) : 2;
      GridPanel panel = openMapPlugin(table, args[2], grids);
      saveChecked(capture(windowBounds(panel)), args[3]);
      System.out.println(
          "SPY_PROBE OK: " + channels.length + " channels decoded, " + grids + " maps drawn");
      System.exit(0);
    } catch (Throwable e) {
      System.out.println("SPY_PROBE FAILED: " + e);
      System.exit(1);
    }
  }

  private interface Check<T> {
    T poll() throws Exception;  // null while not there yet
  }

  private static <T> T waitFor(String what, Check<T> check) throws Exception {
    long start = System.currentTimeMillis();
    for (int poll = 1; System.currentTimeMillis() - start < GIVE_UP_MS; ++poll) {
      T value = onSwingThread(() -> {
        try {
          return check.poll();
        } catch (IndexOutOfBoundsException e) {
          // lcm-spy adds rows to its table model from its LCM thread, not the Swing thread,
          // so a read can meet a row half added: not there yet, poll again.
          return null;
        }
      });
      if (value != null) return value;
      if (poll % 60 == 0) System.out.println("SPY_PROBE waiting for " + what + ": " + lastTable);
      Thread.sleep(POLL_MS);
    }
    throw new IllegalStateException("gave up waiting for " + what + "; table: " + lastTable);
  }

  private static <T> T onSwingThread(Check<T> check) throws Exception {
    AtomicReference<T> result = new AtomicReference<>();
    AtomicReference<Exception> error = new AtomicReference<>();
    SwingUtilities.invokeAndWait(() -> {
      try {
        result.set(check.poll());
      } catch (Exception e) {
        error.set(e);
      }
    });
    if (error.get() != null) throw error.get();
    return result.get();
  }

  private static JTable waitForChannels(String[] channels) throws Exception {
    JTable table = waitFor("lcm-spy's channel table", () -> find(JTable.class));
    String seen = waitFor("channels " + String.join(",", channels) + " with mrslam types",
        () -> decodedRows(table.getModel(), channels));
    System.out.println("SPY_PROBE channel table:\n" + seen);
    lastTable = "";  // the table is no longer what is waited for
    return table;
  }

  // Every expected CHANNEL=TYPE must have a row whose Type column names that lcm type (an
  // undecoded channel shows "?? <fingerprint>" there instead), with a rate above 0 (lcm-spy
  // measures it once a second: the channel is live).
  private static String decodedRows(TableModel model, String[] channels) {
    int nameColumn = column(model, "Channel");
    int typeColumn = column(model, "Type");
    int hzColumn = column(model, "Hz");
    StringBuilder rows = new StringBuilder();
    int decoded = 0;
    for (String expected : channels) {
      String[] channelAndType = expected.split("=");
      for (int row = 0; row < model.getRowCount(); ++row) {
        if (channelAndType[0].equals(model.getValueAt(row, nameColumn))
            && channelAndType[1].equals(model.getValueAt(row, typeColumn))
            && rate(model.getValueAt(row, hzColumn)) > 0) {
          ++decoded;
          rows.append("  ").append(expected).append('\n');
        }
      }
    }
    if (decoded == channels.length) return rows.toString();
    lastTable = tableText(model, nameColumn, typeColumn, hzColumn);
    return null;
  }

  private static double rate(Object hzCell) {
    try {
      return Double.parseDouble(String.valueOf(hzCell).trim());
    } catch (NumberFormatException e) {
      return 0;
    }
  }

  private static String lastTable = "";

  private static String tableText(TableModel model, int nameColumn, int typeColumn,
                                  int hzColumn) {
    StringBuilder text = new StringBuilder();
    for (int row = 0; row < model.getRowCount(); ++row) {
      text.append(model.getValueAt(row, nameColumn)).append('=')
          .append(model.getValueAt(row, typeColumn)).append('@')
          .append(String.valueOf(model.getValueAt(row, hzColumn)).trim()).append("Hz ");
    }
    return text.toString();
  }

  private static int column(TableModel model, String name) {
    for (int c = 0; c < model.getColumnCount(); ++c) {
      if (name.equals(model.getColumnName(c))) return c;
    }
    throw new IllegalStateException("lcm-spy's table has no column " + name);
  }

  // lcm-spy opens its viewer menu on a right click of a row; the plugin adds "Map image".
  private static GridPanel openMapPlugin(JTable table, String gridChannel, int grids)
      throws Exception {
    waitFor("a right click on " + gridChannel + "'s row", () -> {
      table.dispatchEvent(rightClick(table, rowOf(table, gridChannel)));
      return Boolean.TRUE;
    });
    JMenuItem item = waitFor("the \"Map image\" menu item", () -> mapMenuItem());
    onSwingThread(() -> {
      item.doClick();
      MenuSelectionManager.defaultManager().clearSelectedPath();
      return Boolean.TRUE;
    });
    // Two or more: the plugin keeps drawing the live channel, not only the first grid.
    GridPanel panel = waitFor(grids + " drawn maps", () -> {
      GridPanel found = find(GridPanel.class);
      return found != null && found.gridsShown() >= grids ? found : null;
    });
    onSwingThread(() -> {
      SwingUtilities.getWindowAncestor(panel).toFront();
      return Boolean.TRUE;
    });
    Thread.sleep(1000);  // let the raised window repaint before the screenshot
    return panel;
  }

  private static int rowOf(JTable table, String channel) {
    for (int row = 0; row < table.getRowCount(); ++row) {
      if (channel.equals(table.getValueAt(row, 0))) return row;
    }
    throw new IllegalStateException("no row for " + channel);
  }

  private static MouseEvent rightClick(JTable table, int row) {
    Rectangle cell = table.getCellRect(row, 0, true);
    return new MouseEvent(table, MouseEvent.MOUSE_CLICKED, System.currentTimeMillis(),
        InputEvent.BUTTON3_DOWN_MASK, cell.x + 5, cell.y + cell.height / 2, 1, true,
        MouseEvent.BUTTON3);
  }

  private static JMenuItem mapMenuItem() {
    for (MenuElement path : MenuSelectionManager.defaultManager().getSelectedPath()) {
      if (path instanceof JPopupMenu) {
        for (MenuElement item : path.getSubElements()) {
          if (item instanceof JMenuItem && "Map image".equals(((JMenuItem) item).getText())) {
            return (JMenuItem) item;
          }
        }
      }
    }
    for (Window window : Window.getWindows()) {
      JPopupMenu popup = findIn(window, JPopupMenu.class);
      if (popup == null) continue;
      for (Component c : popup.getComponents()) {
        if (c instanceof JMenuItem && "Map image".equals(((JMenuItem) c).getText())) {
          return (JMenuItem) c;
        }
      }
    }
    return null;
  }

  private static <T> T find(Class<T> kind) {
    for (Window window : Window.getWindows()) {
      if (!window.isShowing()) continue;
      T found = findIn(window, kind);
      if (found != null) return found;
    }
    return null;
  }

  private static <T> T findIn(Component component, Class<T> kind) {
    if (kind.isInstance(component)) return kind.cast(component);
    if (!(component instanceof Container)) return null;
    for (Component child : ((Container) component).getComponents()) {
      T found = findIn(child, kind);
      if (found != null) return found;
    }
    return null;
  }

  private static Rectangle windowBounds(Component component) throws Exception {
    return onSwingThread(() -> {
      Window window = SwingUtilities.getWindowAncestor(component);
      return new Rectangle(window.getLocationOnScreen(), window.getSize());
    });
  }

  private static BufferedImage capture(Rectangle area) throws Exception {
    return new Robot().createScreenCapture(area);
  }

  // A screenshot is blank when one colour covers nearly all of it or it has under 3 colours.
  private static void saveChecked(BufferedImage image, String path) throws Exception {
    if (!ImageIO.write(image, "png", new File(path))) throw new IllegalStateException("no png");
    Map<Integer, Integer> counts = new HashMap<>();
    for (int y = 0; y < image.getHeight(); ++y) {
      for (int x = 0; x < image.getWidth(); ++x) counts.merge(image.getRGB(x, y), 1, Integer::sum);
    }
    int dominant = Collections.max(counts.values());
    double share = (double) dominant / (image.getWidth() * image.getHeight());
    System.out.printf("SPY_PROBE %s: %dx%d, %d colours, dominant %.1f%%%n", path,
        image.getWidth(), image.getHeight(), counts.size(), 100 * share);
    if (counts.size() < 3 || share > 0.98) throw new IllegalStateException(path + " is blank");
  }
}
