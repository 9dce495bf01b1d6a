// Tier 4: the styles the model hears, shown live. The default model has no style classifier, so
// the meter stays hidden; the style model, chosen in the list, shows one meter per style, says
// it is listening while it settles, and then names the style it hears in the sample song; a song
// too short to settle one says so when it ends.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { startScratchSession, waitForDance } from './browser.mjs';
import { songSample, writeWav } from './wav.mjs';

let session, page, errors, scratch;

before(async () => {
  session = await startScratchSession('style-meter');
  ({ page, errors, scratch } = session);
});

after(() => session?.close());

const meter = () => page.$eval('#style-heard', (element) => ({
  hidden: element.hidden,
  verdict: element.querySelector('.style-verdict')?.textContent ?? null,
  styles: [...element.querySelectorAll('label')].map((label) => label.textContent.trim()),
  values: [...element.querySelectorAll('meter')].map((m) => m.value),
}));

test('the default model hears no styles: no meter', async () => {
  assert.equal((await meter()).hidden, true);
});

test('the style model shows what it hears in the sample: listening first, then a style', async () => {
  await page.selectOption('#model-select', 'tang-style.gnm');
  await page.waitForFunction(() => !document.getElementById('style-heard').hidden, null, { timeout: 20000 });
  const before = await meter();
  assert.deepEqual(before.styles, ['cha-cha', 'rumba', 'tango', 'waltz']);
  assert.equal(before.verdict, 'Hears: listening…');
  await page.click('#sample');
  await waitForDance(page, 'race1-jt.ogg', 25);
  const settled = await page.waitForFunction(() => {
    const text = document.querySelector('#style-heard .style-verdict').textContent;
    return text !== 'Hears: listening…' ? text : null;
  }, null, { timeout: 40000 });
  const verdict = await settled.jsonValue();
  const after = await meter();
  assert.match(verdict, /^Hears: (cha-cha|rumba|tango|waltz)$/);
  const sum = after.values.reduce((a, b) => a + b, 0);
  assert.ok(Math.abs(sum - 1) < 0.01, `the meters sum to ${sum}`);
  const named = after.styles.indexOf(verdict.replace('Hears: ', ''));
  assert.equal(Math.max(...after.values), after.values[named], `the verdict ${verdict} is not the fullest meter (${after.values})`);
  console.log(`# the sample (race1-jt.ogg) is heard as ${verdict.replace('Hears: ', '')}: ${after.values.map((v) => v.toFixed(2)).join(' ')}`);
  await page.click('#stop');
  assert.deepEqual(errors, []);
});

test('a song too short to settle a style ends with a message that says so', async () => {
  const short = writeWav(path.join(scratch, 'three-seconds.wav'), { seconds: 3, sample: songSample(3) });
  await page.setInputFiles('#file-input', short);
  await page.waitForFunction(() => window.grooveNetDebug.state().status.startsWith('Finished three-seconds.wav'), null, { timeout: 20000 });
  const { status, error } = await page.evaluate(() => window.grooveNetDebug.state());
  assert.match(status, /too short to settle a style/);
  assert.equal(error, false);
  assert.deepEqual(errors, []);
});
