# unbolt::sim — Bullet dynamics and physical replay (issue 6).
