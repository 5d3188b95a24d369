package mrslam.spy;

import java.awt.event.ActionEvent;
import java.io.IOException;
import javax.swing.AbstractAction;
import javax.swing.Action;
import javax.swing.JDesktopPane;
import javax.swing.JInternalFrame;
import javax.swing.SwingUtilities;
import lcm.lcm.LCM;
import lcm.lcm.LCMDataInputStream;
import lcm.lcm.LCMSubscriber;
import lcm.spy.ChannelData;
import lcm.spy.SpyPlugin;
import mrslam.occupancy_grid_t;

/**
 * lcm-spy plugin that draws an occupancy_grid_t channel (a robot's map or MERGED_MAP) as an
 * image. lcm-spy finds it on the classpath; right-click a grid channel and pick "Map image".
 */
public final class OccupancyGridPlugin implements SpyPlugin {
  @Override
  public boolean canHandle(long fingerprint) {
    return fingerprint == occupancy_grid_t.LCM_FINGERPRINT;
  }

  @Override
  public Action getAction(JDesktopPane desktop, ChannelData channel) {
    return new OpenAction(desktop, channel);
  }

  private static final class OpenAction extends AbstractAction {
    private static final long serialVersionUID = 1L;
    private final JDesktopPane desktop;
    private final ChannelData channel;

    OpenAction(JDesktopPane desktop, ChannelData channel) {
      super("Map image");
      this.desktop = desktop;
      this.channel = channel;
    }

    @Override
    public void actionPerformed(ActionEvent event) {
      GridPanel panel = new GridPanel();
      JInternalFrame frame = new JInternalFrame(channel.name, true, true, true, true);
      frame.setContentPane(panel);
      frame.pack();
      frame.setVisible(true);
      desktop.add(frame);
      fillDesktop(desktop, frame);
      subscribe(channel.name, panel, frame);
    }
  }

  // lcm-spy opens a 500 x 400 window per plugin; a map reads better larger, filling it.
  private static void fillDesktop(JDesktopPane desktop, JInternalFrame frame) {
    java.awt.Window window = SwingUtilities.getWindowAncestor(desktop);
    if (window != null) window.setSize(Math.max(window.getWidth(), 720), Math.max(window.getHeight(), 640));
    try {
      frame.setMaximum(true);
    } catch (java.beans.PropertyVetoException e) {
      // Keep the packed size: the map still shows, only smaller.
    }
  }

  // lcm-spy does not hand its LCM object to plugins; LCM.getSingleton() uses LCM_DEFAULT_URL,
  // which `mrslam spy` sets to the run's URL. Channel names are [A-Z0-9_], so the regular
  // expression that subscribe() takes matches exactly this channel.
  private static void subscribe(String channelName, GridPanel panel, JInternalFrame frame) {
    LCMSubscriber subscriber = new GridSubscriber(panel);
    LCM lcm = LCM.getSingleton();
    lcm.subscribe(channelName, subscriber);
    frame.addInternalFrameListener(new javax.swing.event.InternalFrameAdapter() {
      @Override
      public void internalFrameClosed(javax.swing.event.InternalFrameEvent e) {
        lcm.unsubscribe(channelName, subscriber);
      }
    });
  }

  private static final class GridSubscriber implements LCMSubscriber {
    private final GridPanel panel;

    GridSubscriber(GridPanel panel) {
      this.panel = panel;
    }

    @Override
    public void messageReceived(LCM lcm, String channel, LCMDataInputStream in) {
      try {
        occupancy_grid_t grid = new occupancy_grid_t(in);
        SwingUtilities.invokeLater(() -> panel.show(grid));
      } catch (IOException e) {
        System.err.println("mrslam map plugin: undecodable grid on " + channel + ": " + e);
      }
    }
  }
}
