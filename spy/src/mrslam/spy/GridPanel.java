package mrslam.spy;

import java.awt.Color;
import java.awt.Dimension;
import java.awt.Graphics;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.image.BufferedImage;
import javax.swing.JPanel;
import mrslam.occupancy_grid_t;

/** Shows the latest grid of a channel, scaled to fit, with its size and owner underneath. */
public final class GridPanel extends JPanel {
  private static final long serialVersionUID = 1L;
  private static final int CAPTION_HEIGHT = 36;
  private BufferedImage image;
  private String caption = "waiting for a grid...";
  private int gridsShown;

  public GridPanel() {
    setBackground(Color.DARK_GRAY);
    setPreferredSize(new Dimension(640, 520));
  }

  /** How many grids this panel has drawn (tests wait for one). */
  public synchronized int gridsShown() {
    return gridsShown;
  }

  /** Decodes the grid and repaints; a grid that cannot be decoded shows why instead. */
  public synchronized void show(occupancy_grid_t grid) {
    try {
      image = GridImage.toImage(grid);
      ++gridsShown;
      caption = String.format("%s  %d x %d cells at %.3f m  origin (%.2f, %.2f) m in %s",
          grid.robot, grid.width, grid.height, grid.resolution, grid.origin_x, grid.origin_y,
          grid.frame);
    } catch (Exception e) {
      image = null;
      caption = String.format("%s  %d x %d: cannot show: %s", grid.robot, grid.width,
          grid.height, e.getMessage());
    }
    repaint();
  }

  @Override
  protected synchronized void paintComponent(Graphics g) {
    super.paintComponent(g);
    Graphics2D g2 = (Graphics2D) g;
    int areaHeight = Math.max(1, getHeight() - CAPTION_HEIGHT);
    if (image != null) drawFitted(g2, getWidth(), areaHeight);
    g2.setColor(Color.WHITE);
    g2.drawString(caption, 8, getHeight() - CAPTION_HEIGHT / 2 + 4);
  }

  // Nearest-neighbour scaling keeps single occupied cells visible as crisp squares.
  private void drawFitted(Graphics2D g2, int width, int height) {
    double scale = Math.min((double) width / image.getWidth(), (double) height / image.getHeight());
    int w = (int) Math.round(image.getWidth() * scale);
    int h = (int) Math.round(image.getHeight() * scale);
    g2.setRenderingHint(RenderingHints.KEY_INTERPOLATION,
        RenderingHints.VALUE_INTERPOLATION_NEAREST_NEIGHBOR);
    g2.drawImage(image, (width - w) / 2, (height - h) / 2, w, h, null);
  }
}
