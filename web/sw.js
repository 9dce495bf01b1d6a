// The page's service worker: it makes the site work offline once loaded. On install it stores
// every file of the site (files.json lists them; scripts/build-site.mjs writes it and sets
// VERSION to a hash of the site, so that a new deployment installs a new store); it answers the
// site's requests from the network when it can (a new deployment is seen at once) and from the
// store when it cannot. It sends nothing anywhere but the site's own origin: the songs a visitor
// drops are files in the page, never requests.
const VERSION = 'dev';
const CACHE = `groovenet-${VERSION}`;

self.addEventListener('install', (event) => {
  event.waitUntil((async () => {
    const response = await fetch('files.json', { cache: 'no-store' });
    if (!response.ok) throw new Error(`files.json: HTTP ${response.status}`);
    const { files } = await response.json();
    const cache = await caches.open(CACHE);
    await cache.addAll(['./', ...files]);
    await self.skipWaiting();
  })());
});

self.addEventListener('activate', (event) => {
  event.waitUntil((async () => {
    for (const name of await caches.keys()) if (name.startsWith('groovenet-') && name !== CACHE) await caches.delete(name);
    await self.clients.claim();
  })());
});

self.addEventListener('fetch', (event) => {
  const { request } = event;
  if (request.method !== 'GET' || new URL(request.url).origin !== self.location.origin) return;
  event.respondWith(fetch(request).catch(async (error) => {
    const cached = await caches.match(request, { cacheName: CACHE, ignoreSearch: true });
    if (cached) return cached;
    throw error;
  }));
});
