package mrslam.spy;

import java.awt.image.BufferedImage;
import java.lang.reflect.Method;
import mrslam.occupancy_grid_t;

/** Turns an occupancy_grid_t into a picture: unknown grey, free white, occupied black. */
public final class GridImage {
  private static final int UNKNOWN_GREY = 0xCDCDCD;
  private static Method zstdDecompress;
  private static String zstdProblem;

  static {
    findZstd();
  }

  private GridImage() {}

  /** Why zstd grids cannot be shown (null when zstd-jni was found). */
  public static String zstdProblem() {
    return zstdProblem;
  }

  // zstd-jni is looked up by reflection so that the plugin still loads (and shows raw grids)
  // on a machine without libzstd-jni-java.
  private static void findZstd() {
    try {
      Class<?> zstd = Class.forName("com.github.luben.zstd.Zstd");
      zstdDecompress = zstd.getMethod("decompress", byte[].class, int.class);
      zstdDecompress.invoke(null, new byte[0], 0);
    } catch (Throwable e) {
      zstdDecompress = null;
      zstdProblem = "zstd-jni not usable (install libzstd-jni-java): " + rootMessage(e);
    }
  }

  private static String rootMessage(Throwable e) {
    while (e.getCause() != null) e = e.getCause();
    return e.toString();
  }

  /** The grid's cells, one byte each, row-major from the origin cell. */
  public static byte[] cells(occupancy_grid_t grid) throws Exception {
    long expected = (long) grid.width * grid.height;
    if (grid.width <= 0 || grid.height <= 0 || expected > (1L << 28)) {
      throw new IllegalArgumentException("bad size " + grid.width + " x " + grid.height);
    }
    byte[] cells = grid.data;
    if (grid.encoding == occupancy_grid_t.ENCODING_ZSTD) {
      if (zstdDecompress == null) throw new IllegalStateException(zstdProblem);
      cells = (byte[]) zstdDecompress.invoke(null, grid.data, (int) expected);
    } else if (grid.encoding != occupancy_grid_t.ENCODING_RAW) {
      throw new IllegalArgumentException("unknown encoding " + grid.encoding);
    }
    if (cells.length != expected) {
      throw new IllegalArgumentException(
          "holds " + cells.length + " cells, width x height is " + expected);
    }
    return cells;
  }

  /** The grid as an image with +y up (row 0, the origin row, at the bottom). */
  public static BufferedImage toImage(occupancy_grid_t grid) throws Exception {
    byte[] cells = cells(grid);
    BufferedImage image = new BufferedImage(grid.width, grid.height, BufferedImage.TYPE_INT_RGB);
    for (int row = 0; row < grid.height; ++row) {
      for (int col = 0; col < grid.width; ++col) {
        image.setRGB(col, grid.height - 1 - row, cellColour(cells[row * grid.width + col]));
      }
    }
    return image;
  }

  // Values 0..100 are occupancy percent (white to black); anything else is unknown.
  static int cellColour(byte value) {
    if (value < 0 || value > 100) return UNKNOWN_GREY;
    int level = 255 - Math.round(value * 2.55f);
    return (level << 16) | (level << 8) | level;
  }
}
