// Makes the square test inputs of cases.json from larger pictures (bilinear, RGB):
//   node make_inputs.js SRC.png SIZE OUT.png
// The inputs are already at the model's size, so the runner and tfjs see identical tensors.
const fs = require('fs');
const { PNG } = require('pngjs');
const [src, size, out] = process.argv.slice(2);
const img = PNG.sync.read(fs.readFileSync(src));
const n = Number(size);
const dst = new PNG({ width: n, height: n });
for (let y = 0; y < n; y++) {
  for (let x = 0; x < n; x++) {
    const sx = Math.min(img.width - 1, Math.max(0, (x + 0.5) * img.width / n - 0.5));
    const sy = Math.min(img.height - 1, Math.max(0, (y + 0.5) * img.height / n - 0.5));
    const x0 = Math.floor(sx), y0 = Math.floor(sy), x1 = Math.min(x0 + 1, img.width - 1), y1 = Math.min(y0 + 1, img.height - 1);
    const fx = sx - x0, fy = sy - y0;
    for (let c = 0; c < 4; c++) {
      const p = (xx, yy) => img.data[4 * (yy * img.width + xx) + c];
      const v = (p(x0, y0) * (1 - fx) + p(x1, y0) * fx) * (1 - fy) + (p(x0, y1) * (1 - fx) + p(x1, y1) * fx) * fy;
      dst.data[4 * (y * n + x) + c] = c === 3 ? 255 : Math.round(v);
    }
  }
}
fs.writeFileSync(out, PNG.sync.write(dst, { colorType: 2 }));
